package EDU.gatech.cc.is.clay;

/** An int node: subclasses supply {@link #Value}; as a boolean it is "not zero". */
public abstract class NodeInt extends NodeScalar {
    public abstract int Value(long timestamp);

    @Override
    public double doubleValue(long timestamp) {
        return Value(timestamp);
    }

    @Override
    public int intValue(long timestamp) {
        return Value(timestamp);
    }

    @Override
    public boolean booleanValue(long timestamp) {
        return Value(timestamp) != 0;
    }
}
