package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/** A node whose value is an array of vectors. */
public abstract class NodeVec2Array extends Node {
    public abstract Vec2[] Value(long timestamp);
}
