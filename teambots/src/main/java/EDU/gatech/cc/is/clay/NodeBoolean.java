package EDU.gatech.cc.is.clay;

/** A boolean node: subclasses supply {@link #Value}; the scalar forms are 1/0. */
public abstract class NodeBoolean extends NodeScalar {
    public abstract boolean Value(long timestamp);

    @Override
    public double doubleValue(long timestamp) {
        return Value(timestamp) ? 1.0 : 0.0;
    }

    @Override
    public int intValue(long timestamp) {
        return Value(timestamp) ? 1 : 0;
    }

    @Override
    public boolean booleanValue(long timestamp) {
        return Value(timestamp);
    }
}
