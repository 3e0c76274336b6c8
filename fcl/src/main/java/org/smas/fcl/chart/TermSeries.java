package org.smas.fcl.chart;

import org.jfree.data.xy.XYSeries;
import org.smas.fcl.Term;
import org.smas.fcl.membership.Membership;
import org.smas.fcl.membership.PiecewiseLinear;
import org.smas.fcl.membership.Singleton;

/**
 * A term's membership function as a chart series, μ(x) over a range: the one drawing of a term that the
 * {@code fcl chart} images and the control panel's live charts share.
 */
public final class TermSeries {
    private static final int SAMPLES = 400;

    private TermSeries() {
    }

    /**
     * The term's μ(x) from {@code from} to {@code to}: a vertical line for a singleton, the exact corners of a
     * point-list term (its end values held to the range), sampled otherwise.
     */
    public static XYSeries of(Term t, double from, double to) {
        XYSeries s = new XYSeries(t.name(), false, true);
        Membership m = t.membership();
        PiecewiseLinear p = m.asPiecewiseLinear();
        if (m instanceof Singleton single) {
            s.add(single.value(), 0.0);
            s.add(single.value(), 1.0);
        } else if (p != null) {
            if (from < p.x(0)) {
                s.add(from, p.y(0));
            }
            for (int i = 0; i < p.size(); i++) {
                s.add(p.x(i), p.y(i));
            }
            if (to > p.x(p.size() - 1)) {
                s.add(to, p.y(p.size() - 1));
            }
        } else {
            for (int i = 0; i <= SAMPLES; i++) {
                double x = from + (to - from) * i / SAMPLES;
                s.add(x, m.degree(x));
            }
        }
        return s;
    }
}
