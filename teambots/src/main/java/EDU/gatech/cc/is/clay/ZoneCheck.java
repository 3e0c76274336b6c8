package EDU.gatech.cc.is.clay;

/**
 * The two radii of the attraction, avoidance and swirl nodes: an outer one that must not be smaller than the
 * inner one, neither negative; otherwise a one-line diagnostic and the defaults 1.0 and 0.0.
 */
final class ZoneCheck {
    final double outer;
    final double inner;

    ZoneCheck(String node, double outer, double inner) {
        if (outer < inner || outer < 0 || inner < 0) {
            System.out.println(node + ": illegal parameters (" + outer + ", " + inner + "), using 1.0 and 0.0");
            this.outer = 1.0;
            this.inner = 0.0;
        } else {
            this.outer = outer;
            this.inner = inner;
        }
    }
}
