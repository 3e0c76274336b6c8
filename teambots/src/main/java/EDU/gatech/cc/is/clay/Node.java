package EDU.gatech.cc.is.clay;

/**
 * A node of a Clay behaviour graph. Nodes are pulled: {@code Value(ts)} computes from the embedded nodes'
 * values at the same timestamp, and most nodes cache their output per timestamp (TeamBots 2.0e semantics).
 */
public class Node {
    /** A compile-time constant: team helpers initialise their own flag from it. */
    public static final boolean DEBUG = false;

    protected Node[] embedded_nodes;

    public void initTrial() {
    }
}
