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

    /** 0 inside the inner radius, rising linearly to 1 at the outer one, 1 beyond (attraction). */
    double rise(double d) {
        if (d < inner) {
            return 0;
        }
        return d < outer ? (d - inner) / (outer - inner) : 1;
    }

    /** 1 inside the inner radius, falling linearly to 0 at the outer one, 0 beyond (repulsion, swirl). */
    double fall(double d) {
        if (d < inner) {
            return 1;
        }
        return d < outer ? (outer - d) / (outer - inner) : 0;
    }
}
