package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Units;
import EDU.gatech.cc.is.util.Vec2;

/**
 * A sideways push round an obstacle towards a reference direction, when the obstacle lies within 90° of it:
 * length 1 inside the safety radius, falling linearly to 0 at the sphere. Turns the obstacle's vector in place.
 */
public class v_Swirl_vv extends CachedVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    private final ZoneCheck zone;
    private final NodeVec2 obstacle;
    private final NodeVec2 reference;

    public v_Swirl_vv(double sphere, double safety, NodeVec2 obstacle, NodeVec2 reference) {
        this.zone = new ZoneCheck("v_Swirl_vv", sphere, safety);
        this.obstacle = obstacle;
        this.reference = reference;
    }

    @Override
    void recompute(long timestamp) {
        last.setr(0);
        Vec2 o = obstacle.Value(timestamp);
        double h = reference.Value(timestamp).t;
        double turn = -Units.BestTurnRad(h, o.t);
        if (Math.abs(turn) < Math.PI / 2) {
            o.sett(turn < 0 ? o.t - Math.PI / 2 : o.t + Math.PI / 2);
            o.setr(zone.fall(o.r));
            last.add(o);
        }
    }
}
