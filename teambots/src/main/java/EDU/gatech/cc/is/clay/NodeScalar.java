package EDU.gatech.cc.is.clay;

/** A node whose value reads as a number, an int or a boolean. */
public abstract class NodeScalar extends Node {
    public abstract double doubleValue(long timestamp);

    public abstract int intValue(long timestamp);

    public abstract boolean booleanValue(long timestamp);
}
