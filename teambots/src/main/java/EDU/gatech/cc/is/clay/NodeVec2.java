package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/** A vector node. */
public abstract class NodeVec2 extends Node {
    public abstract Vec2 Value(long timestamp);
}
