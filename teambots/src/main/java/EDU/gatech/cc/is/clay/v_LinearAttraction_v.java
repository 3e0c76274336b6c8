package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/**
 * Attraction to a target: the target's direction with a length ramping from 0 at the dead-zone radius to 1 at
 * the controlled-zone radius (1 beyond). Rescales the input's vector in place and keeps it.
 */
public class v_LinearAttraction_v extends CachedVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    private final ZoneCheck zone;
    private final NodeVec2 target;

    public v_LinearAttraction_v(double controlledZone, double deadZone, NodeVec2 target) {
        this.zone = new ZoneCheck("v_LinearAttraction_v", controlledZone, deadZone);
        this.target = target;
    }

    @Override
    void recompute(long timestamp) {
        Vec2 g = target.Value(timestamp);
        g.setr(zone.rise(g.r));
        last = g;
    }
}
