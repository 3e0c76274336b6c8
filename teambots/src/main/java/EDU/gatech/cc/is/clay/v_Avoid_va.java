package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Units;
import EDU.gatech.cc.is.util.Vec2;

/**
 * Linear repulsion from every obstacle: 1 at the safety radius, 0 at the sphere, HUGE inside the safety radius.
 * A sum longer than 1 is cut back to the strongest single repulsion. Rewrites the input array's vectors.
 */
public class v_Avoid_va extends CachedVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    private final ZoneCheck zone;
    private final NodeVec2Array obstacles;

    public v_Avoid_va(double sphere, double safety, NodeVec2Array obstacles) {
        this.zone = new ZoneCheck("v_Avoid_va", sphere, safety);
        this.obstacles = obstacles;
    }

    @Override
    void recompute(long timestamp) {
        last.setr(0);
        double strongest = 0;
        for (Vec2 o : obstacles.Value(timestamp)) {
            // inside the safety radius the repulsion is HUGE, so that it dominates any weighted sum
            double m = o.r < zone.inner ? -Units.HUGE : -zone.fall(o.r);
            o.setr(m);
            strongest = Math.max(strongest, Math.abs(m));
            last.add(o);
        }
        if (last.r > 1) {
            last.setr(strongest);
        }
    }
}
