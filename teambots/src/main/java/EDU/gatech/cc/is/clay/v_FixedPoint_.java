package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/** A constant point; every call returns a fresh copy. */
public class v_FixedPoint_ extends NodeVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    private final Vec2 point;

    public v_FixedPoint_(double x, double y) {
        point = new Vec2(x, y);
    }

    @Override
    public Vec2 Value(long timestamp) {
        return new Vec2(point.x, point.y);
    }
}
