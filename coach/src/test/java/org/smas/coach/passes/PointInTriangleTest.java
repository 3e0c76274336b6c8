package org.smas.coach.passes;

import static org.assertj.core.api.Assertions.assertThat;

import net.jqwik.api.Assume;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.smas.geom.Vec2;

class PointInTriangleTest {

    private static final Vec2 A = new Vec2(0, 0);
    private static final Vec2 B = new Vec2(4, 0);
    private static final Vec2 C = new Vec2(0, 3);

    @Test
    void pointInsideIsInside() {
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(1, 1))).isTrue();
    }

    @Test
    void pointOutsideIsOutside() {
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(3, 3))).isFalse();
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(-0.1, 1))).isFalse();
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(1, -0.1))).isFalse();
    }

    @Test
    void pointBeyondAnEdgeLineButInsideTheOtherTwoIsOutside() {
        // on the far side of the hypotenuse only
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(2.1, 1.5))).isFalse();
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(1.9, 1.5))).isTrue();
    }

    @Test
    void pointOnAnEdgeIsInside() {
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(2, 0))).isTrue();
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(0, 1.5))).isTrue();
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(2, 1.5))).isTrue();
    }

    @Test
    void vertexIsInside() {
        assertThat(PointInTriangle.contains(A, B, C, A)).isTrue();
        assertThat(PointInTriangle.contains(A, B, C, B)).isTrue();
        assertThat(PointInTriangle.contains(A, B, C, C)).isTrue();
    }

    @Test
    void pointOnTheLineOfAnEdgeButPastTheTriangleIsOutside() {
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(5, 0))).isFalse();
        assertThat(PointInTriangle.contains(A, B, C, new Vec2(0, -1))).isFalse();
    }

    @Test
    void degenerateTriangleContainsNothing() {
        Vec2 a = new Vec2(0, 0), b = new Vec2(1, 1), c = new Vec2(2, 2);
        assertThat(PointInTriangle.contains(a, b, c, new Vec2(0.5, 0.5))).isFalse();
        assertThat(PointInTriangle.contains(a, b, c, b)).isFalse();
        assertThat(PointInTriangle.contains(a, b, c, new Vec2(3, 3))).isFalse();
        assertThat(PointInTriangle.contains(a, b, c, new Vec2(1, 0))).isFalse();
        // all three vertices the same point
        assertThat(PointInTriangle.contains(a, a, a, a)).isFalse();
    }

    @Test
    void vertexOrderDoesNotMatter() {
        Vec2 p = new Vec2(1, 1);
        assertThat(PointInTriangle.contains(C, B, A, p)).isTrue();
        assertThat(PointInTriangle.contains(B, A, C, p)).isTrue();
        assertThat(PointInTriangle.contains(C, B, A, new Vec2(3, 3))).isFalse();
    }

    /** Against an independent method: barycentric coordinates, away from the boundary. */
    @Property(tries = 2000)
    void agreesWithBarycentricCoordinates(
            @ForAll @DoubleRange(min = -2, max = 2) double ax, @ForAll @DoubleRange(min = -2, max = 2) double ay,
            @ForAll @DoubleRange(min = -2, max = 2) double bx, @ForAll @DoubleRange(min = -2, max = 2) double by,
            @ForAll @DoubleRange(min = -2, max = 2) double cx, @ForAll @DoubleRange(min = -2, max = 2) double cy,
            @ForAll @DoubleRange(min = -2, max = 2) double px, @ForAll @DoubleRange(min = -2, max = 2) double py) {
        double det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy);
        Assume.that(Math.abs(det) > 1e-3);
        double l1 = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / det;
        double l2 = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / det;
        double l3 = 1 - l1 - l2;
        double margin = Math.min(l1, Math.min(l2, l3));
        Assume.that(Math.abs(margin) > 1e-6);
        assertThat(PointInTriangle.contains(ax, ay, bx, by, cx, cy, px, py)).isEqualTo(margin > 0);
    }

    /** Degenerate triangles on a dyadic grid, where the arithmetic is exact and the points truly collinear. */
    @Property(tries = 500)
    void collinearVerticesNeverContainAPoint(
            @ForAll @IntRange(min = -32, max = 32) int ox, @ForAll @IntRange(min = -32, max = 32) int oy,
            @ForAll @IntRange(min = -8, max = 8) int dx, @ForAll @IntRange(min = -8, max = 8) int dy,
            @ForAll @IntRange(min = -40, max = 40) int t,
            @ForAll @IntRange(min = -40, max = 40) int px, @ForAll @IntRange(min = -40, max = 40) int py) {
        double s = 1 / 16.0;
        double ax = ox * s, ay = oy * s, bx = (ox + dx) * s, by = (oy + dy) * s;
        double cx = (ox + 2 * dx) * s, cy = (oy + 2 * dy) * s;
        assertThat(PointInTriangle.contains(ax, ay, bx, by, cx, cy, px * s, py * s)).isFalse();
        // on the line itself, inside and outside the segment
        assertThat(PointInTriangle.contains(ax, ay, bx, by, cx, cy, ax + t * dx * s / 16, ay + t * dy * s / 16))
                .isFalse();
    }
}
