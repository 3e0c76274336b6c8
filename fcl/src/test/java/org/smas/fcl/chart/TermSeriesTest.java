package org.smas.fcl.chart;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.jfree.data.xy.XYSeries;
import org.junit.jupiter.api.Test;
import org.smas.fcl.Term;
import org.smas.fcl.membership.Gaussian;
import org.smas.fcl.membership.PiecewiseLinear;
import org.smas.fcl.membership.Singleton;

class TermSeriesTest {

    @Test
    void aPointListTermKeepsItsCornersAndHoldsItsEndsToTheRange() {
        Term near = new Term("near", new PiecewiseLinear(new double[] {1, 2, 3}, new double[] {1, 1, 0}));
        XYSeries s = TermSeries.of(near, 0, 5);
        assertThat(s.getKey()).isEqualTo("near");
        assertThat(s.getItemCount()).isEqualTo(5);
        double[][] points = {{0, 1}, {1, 1}, {2, 1}, {3, 0}, {5, 0}};
        for (int i = 0; i < points.length; i++) {
            assertThat(s.getX(i).doubleValue()).isEqualTo(points[i][0]);
            assertThat(s.getY(i).doubleValue()).isEqualTo(points[i][1]);
        }
    }

    @Test
    void aSingletonIsAVerticalLine() {
        XYSeries s = TermSeries.of(new Term("kick", new Singleton(0.5)), 0, 1);
        assertThat(s.getItemCount()).isEqualTo(2);
        assertThat(s.getX(0).doubleValue()).isEqualTo(0.5);
        assertThat(s.getX(1).doubleValue()).isEqualTo(0.5);
        assertThat(s.getY(0).doubleValue()).isZero();
        assertThat(s.getY(1).doubleValue()).isEqualTo(1.0);
    }

    @Test
    void aCurveIsSampledOverTheWholeRange() {
        XYSeries s = TermSeries.of(new Term("mid", new Gaussian(0, 1)), -4, 4);
        assertThat(s.getMinX()).isEqualTo(-4);
        assertThat(s.getMaxX()).isEqualTo(4);
        assertThat(s.getMaxY()).isCloseTo(1.0, within(1e-9));
        assertThat(s.getItemCount()).isGreaterThan(100);
    }
}
