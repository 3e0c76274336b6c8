package org.smas.coach.passes;

import org.smas.geom.Vec2;

/**
 * The design's same-side point-in-triangle test (DESIGN.md §4 step 4): with m = P − vertex for each of the
 * three vertices, the cross products of the m-vectors of the pairs (A,B), (B,C), (C,A) must not disagree
 * in sign. Six subtractions make the m-vectors, each cross product costs two multiplications and one
 * subtraction: 9 subtractions and 6 multiplications, no angles, no trigonometry.
 *
 * <p>Boundary behaviour, chosen for the coach's use (an opponent standing on the edge of a passing lane
 * blocks it):
 * <ul>
 *   <li>The triangle is <em>closed</em>: a point on an edge or on a vertex is inside (one or two of the
 *       cross products are zero, the others agree).</li>
 *   <li>A <em>degenerate</em> triangle (three collinear vertices, zero area) contains no point at all: a
 *       lane of no width cannot hold an opponent. The test needs no extra arithmetic for this: for such a
 *       triangle the three cross products sum to zero, so they agree in sign only when all are zero, and
 *       all three are zero for no point of a proper triangle.</li>
 * </ul>
 * Vertex order (clockwise or counter-clockwise) does not matter.
 */
final class PointInTriangle {

    private PointInTriangle() {
    }

    /** True when (px, py) lies inside or on the boundary of the proper triangle (ax, ay), (bx, by), (cx, cy). */
    static boolean contains(double ax, double ay, double bx, double by, double cx, double cy,
                                   double px, double py) {
        double max = px - ax, may = py - ay;
        double mbx = px - bx, mby = py - by;
        double mcx = px - cx, mcy = py - cy;
        double ab = max * mby - may * mbx;
        double bc = mbx * mcy - mby * mcx;
        double ca = mcx * may - mcy * max;
        boolean noneNegative = ab >= 0 && bc >= 0 && ca >= 0;
        boolean nonePositive = ab <= 0 && bc <= 0 && ca <= 0;
        // all three zero only for a degenerate triangle with P on its line: outside by definition
        return (noneNegative || nonePositive) && !(ab == 0 && bc == 0 && ca == 0);
    }

    /** {@link #contains(double, double, double, double, double, double, double, double)} on vectors. */
    static boolean contains(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
        return contains(a.x(), a.y(), b.x(), b.y(), c.x(), c.y(), p.x(), p.y());
    }
}
