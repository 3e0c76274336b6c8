package org.smas.fcl.engine;

import org.smas.fcl.Accumulation;
import org.smas.fcl.DefuzzMethod;

/**
 * Exact defuzzification of a piecewise-linear output set. On every elementary interval of the
 * output's grid each activated term is linear; clip points (MIN activation), crossings of the
 * activated terms (MAX) and of the bound 1 (BSUM) split it further, so that the accumulated set
 * is one straight piece between consecutive cuts. COG then integrates the pieces in closed form;
 * MM/LM/RM read the maxima off them. Mutable scratch: one instance per evaluator and output.
 */
public final class ExactDefuzzifier {
    private final OutputModel model;
    private final Accumulation accumulation;
    private final DefuzzMethod method;

    // activated terms on the current interval
    private final double[] ya;
    private final double[] yb;
    private final double[] lev;
    private final boolean[] prd;
    private final double[] fu;
    private final double[] fv;
    private double[] cuts;
    private double[] cross;

    // pieces of the accumulated set (for MM/LM/RM)
    private double[] pieceP = new double[64];
    private double[] pieceQ = new double[64];
    private double[] pieceFp = new double[64];
    private double[] pieceFq = new double[64];
    private int pieces;

    private double area;
    private double moment;

    /** {@code maxEntries}: the most activated terms one evaluation can produce (see {@link ActivatedSet#capacity()}). */
    public ExactDefuzzifier(OutputModel model, int maxEntries) {
        this.model = model;
        this.accumulation = model.variable.accumulation();
        this.method = model.variable.method();
        int n = Math.max(1, maxEntries);
        ya = new double[n];
        yb = new double[n];
        lev = new double[n];
        prd = new boolean[n];
        fu = new double[n];
        fv = new double[n];
        cuts = new double[n + 2];
        cross = new double[n * n + 2];
    }

    /** The defuzzified value, or NaN when the set is empty (the caller applies DEFAULT). */
    public double defuzzify(ActivatedSet set) {
        if (method == DefuzzMethod.COGS) {
            return Singletons.centroid(model, set, accumulation);
        }
        area = 0;
        moment = 0;
        pieces = 0;
        final int g = model.intervals;
        final double[] grid = model.grid;
        final int count = set.count;
        if (count == 0) {
            return Double.NaN;
        }
        int jFrom = g;
        int jTo = -1;
        for (int e = 0; e < count; e++) {
            int t = set.term[e];
            jFrom = Math.min(jFrom, model.firstInterval[t]);
            jTo = Math.max(jTo, model.lastInterval[t]);
        }
        for (int j = jFrom; j <= jTo; j++) {
            int m = 0;
            for (int e = 0; e < count; e++) {
                int t = set.term[e];
                if (j < model.firstInterval[t] || j > model.lastInterval[t]) {
                    continue;
                }
                double a = model.left[t * g + j];
                double b = model.right[t * g + j];
                if (a == 0 && b == 0) {
                    continue;
                }
                ya[m] = a;
                yb[m] = b;
                lev[m] = set.level[e];
                prd[m] = set.prod[e];
                m++;
            }
            if (m > 0) {
                interval(grid[j], grid[j + 1], m);
            }
        }
        switch (method) {
            case COG:
                return area > 0 ? moment / area : Double.NaN;
            case MM:
                return meanOfMaxima();
            case LM:
                return extremeMaximum(true);
            case RM:
                return extremeMaximum(false);
            default:
                throw new IllegalStateException(method.name());
        }
    }

    private void interval(double a, double b, int m) {
        if (m == 1) { // the usual case: one activated term on this interval
            double l = lev[0];
            double y0 = ya[0];
            double y1 = yb[0];
            if (prd[0]) {
                piece(a, b, l * y0, l * y1);
            } else if ((y0 - l) * (y1 - l) < 0) {
                double x = a + (l - y0) / (y1 - y0) * (b - a);
                piece(a, x, Math.min(l, y0), l);
                piece(x, b, l, Math.min(l, y1));
            } else {
                piece(a, b, Math.min(l, y0), Math.min(l, y1));
            }
            return;
        }
        int nc = 0;
        cuts[nc++] = a;
        for (int k = 0; k < m; k++) {
            if (!prd[k]) {
                double l = lev[k];
                if ((ya[k] - l) * (yb[k] - l) < 0) {
                    double x = a + (l - ya[k]) / (yb[k] - ya[k]) * (b - a);
                    if (x > a && x < b) {
                        cuts[nc++] = x;
                    }
                }
            }
        }
        cuts[nc++] = b;
        sort(cuts, 1, nc - 1);
        for (int c = 0; c + 1 < nc; c++) {
            double u = cuts[c];
            double v = cuts[c + 1];
            if (!(v > u)) {
                continue;
            }
            for (int k = 0; k < m; k++) {
                fu[k] = activated(k, a, b, u);
                fv[k] = activated(k, a, b, v);
            }
            accumulate(u, v, m);
        }
    }

    /** Activated term k at x, for a ≤ x ≤ b. */
    private double activated(int k, double a, double b, double x) {
        double y = x == a ? ya[k] : x == b ? yb[k] : ya[k] + (yb[k] - ya[k]) * ((x - a) / (b - a));
        return prd[k] ? lev[k] * y : Math.min(lev[k], y);
    }

    /** Every activated term is linear on [u, v]. */
    private void accumulate(double u, double v, int m) {
        if (m == 1) {
            piece(u, v, fu[0], fv[0]);
            return;
        }
        switch (accumulation) {
            case SUM: {
                double su = 0;
                double sv = 0;
                for (int k = 0; k < m; k++) {
                    su += fu[k];
                    sv += fv[k];
                }
                piece(u, v, su, sv);
                return;
            }
            case BSUM: {
                double su = 0;
                double sv = 0;
                for (int k = 0; k < m; k++) {
                    su += fu[k];
                    sv += fv[k];
                }
                if ((su - 1) * (sv - 1) < 0) {
                    double x = u + (1 - su) / (sv - su) * (v - u);
                    piece(u, x, Math.min(1, su), 1);
                    piece(x, v, 1, Math.min(1, sv));
                } else {
                    piece(u, v, Math.min(1, su), Math.min(1, sv));
                }
                return;
            }
            default:
                maxEnvelope(u, v, m);
        }
    }

    /** Upper envelope of m lines on [u, v]: split at every pairwise crossing, then max per piece. */
    private void maxEnvelope(double u, double v, int m) {
        int nx = 0;
        cross[nx++] = u;
        for (int k = 0; k < m; k++) {
            for (int l = k + 1; l < m; l++) {
                double d0 = fu[k] - fu[l];
                double d1 = fv[k] - fv[l];
                if (d0 * d1 < 0) {
                    double x = u + (v - u) * (d0 / (d0 - d1));
                    if (x > u && x < v) {
                        cross[nx++] = x;
                    }
                }
            }
        }
        cross[nx++] = v;
        if (nx == 2) {
            piece(u, v, max(fu, m), max(fv, m));
            return;
        }
        sort(cross, 1, nx - 1);
        double p = u;
        double fp = max(fu, m);
        for (int c = 1; c < nx; c++) {
            double q = cross[c];
            double fq;
            if (c == nx - 1) {
                fq = max(fv, m);
            } else {
                fq = 0;
                double s = (q - u) / (v - u);
                for (int k = 0; k < m; k++) {
                    fq = Math.max(fq, fu[k] + (fv[k] - fu[k]) * s);
                }
            }
            if (q > p) {
                piece(p, q, fp, fq);
            }
            p = q;
            fp = fq;
        }
    }

    private static double max(double[] f, int m) {
        double r = f[0];
        for (int k = 1; k < m; k++) {
            r = Math.max(r, f[k]);
        }
        return r;
    }

    private void piece(double p, double q, double fp, double fq) {
        double w = q - p;
        area += w * (fp + fq) * 0.5;
        moment += w * (fp * (2 * p + q) + fq * (p + 2 * q)) / 6.0;
        if (method != DefuzzMethod.COG) {
            if (pieces == pieceP.length) {
                grow();
            }
            pieceP[pieces] = p;
            pieceQ[pieces] = q;
            pieceFp[pieces] = fp;
            pieceFq[pieces] = fq;
            pieces++;
        }
    }

    private void grow() {
        int n = pieceP.length * 2;
        pieceP = java.util.Arrays.copyOf(pieceP, n);
        pieceQ = java.util.Arrays.copyOf(pieceQ, n);
        pieceFp = java.util.Arrays.copyOf(pieceFp, n);
        pieceFq = java.util.Arrays.copyOf(pieceFq, n);
    }

    private double highest() {
        double top = 0;
        for (int i = 0; i < pieces; i++) {
            top = Math.max(top, Math.max(pieceFp[i], pieceFq[i]));
        }
        return top;
    }

    /** Average of the midpoints of all maximal plateaus (a lone peak is a plateau of width 0). */
    private double meanOfMaxima() {
        double top = highest();
        if (!(top > 0)) {
            return Double.NaN;
        }
        double sumMid = 0;
        int runs = 0;
        boolean open = false;
        double rs = 0;
        double re = 0;
        for (int i = 0; i < pieces; i++) {
            double p = pieceP[i];
            double q = pieceQ[i];
            boolean atP = pieceFp[i] == top;
            boolean atQ = pieceFq[i] == top;
            if (atP) {
                if (!(open && re == p)) {
                    if (open) {
                        sumMid += (rs + re) / 2;
                        runs++;
                    }
                    open = true;
                    rs = p;
                    re = p;
                }
                if (atQ) {
                    re = q;
                    continue;
                }
            }
            if (open) {
                sumMid += (rs + re) / 2;
                runs++;
                open = false;
            }
            if (atQ) {
                open = true;
                rs = q;
                re = q;
            }
        }
        if (open) {
            sumMid += (rs + re) / 2;
            runs++;
        }
        return sumMid / runs;
    }

    private double extremeMaximum(boolean leftmost) {
        double top = highest();
        if (!(top > 0)) {
            return Double.NaN;
        }
        if (leftmost) {
            for (int i = 0; i < pieces; i++) {
                if (pieceFp[i] == top) {
                    return pieceP[i];
                }
                if (pieceFq[i] == top) {
                    return pieceQ[i];
                }
            }
        } else {
            for (int i = pieces - 1; i >= 0; i--) {
                if (pieceFq[i] == top) {
                    return pieceQ[i];
                }
                if (pieceFp[i] == top) {
                    return pieceP[i];
                }
            }
        }
        return Double.NaN;
    }

    private static void sort(double[] a, int from, int to) {
        for (int i = from + 1; i < to; i++) {
            double v = a[i];
            int k = i - 1;
            while (k >= from && a[k] > v) {
                a[k + 1] = a[k];
                k--;
            }
            a[k + 1] = v;
        }
    }
}
