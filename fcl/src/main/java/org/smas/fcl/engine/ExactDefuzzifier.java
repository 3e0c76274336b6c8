package org.smas.fcl.engine;

import java.util.Arrays;

import org.smas.fcl.Accumulation;
import org.smas.fcl.DefuzzMethod;

/**
 * Exact defuzzification of a piecewise-linear output set. On every elementary interval of the
 * output's grid each activated term is linear; clip points (MIN activation), crossings of the
 * activated terms (MAX) and of the bound 1 (BSUM, NSUM) split it further, so that the accumulated
 * set is one straight piece between consecutive cuts (under PROBOR, 1 − Π(1 − fₖ), a polynomial
 * piece). COG and COA integrate the pieces in closed form; MM/LM/RM read the maximum set off them.
 *
 * <p>The maximum set is {x : μ(x) ≥ top·(1 − 10⁻¹²)} (the tolerance absorbs rounding of
 * computed cut points): LM and RM are its smallest and largest points, MM its centre of mass,
 * plateaus weighted by their length; when it has no length (isolated peaks) MM is the mean of its
 * points. Mutable scratch: one instance per evaluator and output.
 */
public final class ExactDefuzzifier {
    /** Relative tolerance of the maximum set. */
    static final double MAX_TOLERANCE = 1e-12;

    private final OutputModel model;
    private final Accumulation accumulation;
    private final DefuzzMethod method;
    private final boolean keepPieces;

    // activated terms on the current interval
    private final double[] ya;
    private final double[] yb;
    private final double[] lev;
    private final boolean[] prd;
    private final double[] fu;
    private final double[] fv;
    private final double[] cuts;
    private final int[] cutOwner;
    private final double[] cross;
    private final double[] poly;

    // pieces of the accumulated set (for MM/LM/RM/COA); a polynomial piece keeps its coefficients in t ∈ [0, 1]
    private double[] pieceP = new double[64];
    private double[] pieceQ = new double[64];
    private double[] pieceFp = new double[64];
    private double[] pieceFq = new double[64];
    private int[] pieceCoef = new int[64]; // −1: linear piece; else offset into coef (degree at coef[offset])
    private double[] coef = new double[64];
    private int coefs;
    private int pieces;

    private double area;
    private double moment;

    /** {@code maxEntries}: the most activated terms one evaluation can produce (see {@link ActivatedSet#capacity()}). */
    public ExactDefuzzifier(OutputModel model, int maxEntries) {
        this.model = model;
        this.accumulation = model.variable.accumulation();
        this.method = model.variable.method();
        this.keepPieces = method != DefuzzMethod.COG;
        int n = Math.max(1, maxEntries);
        ya = new double[n];
        yb = new double[n];
        lev = new double[n];
        prd = new boolean[n];
        fu = new double[n];
        fv = new double[n];
        cuts = new double[n + 2];
        cutOwner = new int[n + 2];
        cross = new double[n * n + 2];
        poly = new double[n + 2];
    }

    /** The defuzzified value, or NaN when the set is empty (the caller applies DEFAULT). */
    public double defuzzify(ActivatedSet set) {
        if (method.discrete()) {
            return Singletons.centroid(model, set, accumulation);
        }
        if (model.degenerate) { // an empty universe: the set is a point at lo
            return set.count > 0 && model.pointValue(set) > 0 ? model.lo : Double.NaN;
        }
        area = 0;
        moment = 0;
        pieces = 0;
        coefs = 0;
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
            case COA:
                return centreOfArea();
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
        cuts[nc] = a;
        cutOwner[nc++] = -1;
        for (int k = 0; k < m; k++) {
            if (!prd[k]) {
                double l = lev[k];
                if ((ya[k] - l) * (yb[k] - l) < 0) {
                    double x = a + (l - ya[k]) / (yb[k] - ya[k]) * (b - a);
                    if (x > a && x < b) {
                        cuts[nc] = x;
                        cutOwner[nc++] = k;
                    }
                }
            }
        }
        cuts[nc] = b;
        cutOwner[nc++] = -1;
        sort(cuts, cutOwner, 1, nc - 1);
        for (int c = 0; c + 1 < nc; c++) {
            double u = cuts[c];
            double v = cuts[c + 1];
            if (!(v > u)) {
                continue;
            }
            for (int k = 0; k < m; k++) {
                // at its own clip point a clipped term is exactly at its level (no rounding of the cut)
                fu[k] = cutOwner[c] == k ? lev[k] : activated(k, a, b, u);
                fv[k] = cutOwner[c + 1] == k ? lev[k] : activated(k, a, b, v);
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
            case BSUM:
            case NSUM: { // pairwise (a + b) / max(1, a + b) is min(1, a + b): the bounded sum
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
            case PROBOR:
                probabilisticOr(u, v, m);
                return;
            default:
                maxEnvelope(u, v, m);
        }
    }

    /**
     * 1 − Π(1 − fₖ) with every fₖ linear on [u, v]: a polynomial in t = (x − u)/(v − u), integrated
     * term by term. Π(1 − fₖ) is a product of non-negative linear factors, hence log-concave, so
     * the accumulated set takes its maximum on [u, v] at an end unless it is constant there.
     */
    private void probabilisticOr(double u, double v, int m) {
        // P(t) = Π (1 − fu[k] − (fv[k] − fu[k]) t), coefficients poly[0..m]
        poly[0] = 1;
        int deg = 0;
        for (int k = 0; k < m; k++) {
            double c0 = 1 - fu[k];
            double c1 = -(fv[k] - fu[k]);
            poly[deg + 1] = 0;
            for (int i = deg + 1; i >= 1; i--) {
                poly[i] = poly[i] * c0 + poly[i - 1] * c1;
            }
            poly[0] *= c0;
            deg++;
        }
        // constant when every factor is, or when one is identically 0 (a term at 1 throughout)
        boolean constant = true;
        for (int i = 1; i <= deg; i++) {
            if (poly[i] != 0) {
                constant = false;
            }
        }
        // g(t) = 1 − P(t)
        double w = v - u;
        double i0 = 0; // ∫₀¹ g dt
        double i1 = 0; // ∫₀¹ t·g dt
        for (int i = 0; i <= deg; i++) {
            double c = i == 0 ? 1 - poly[0] : -poly[i];
            i0 += c / (i + 1);
            i1 += c / (i + 2);
        }
        area += w * i0;
        moment += w * (u * i0 + w * i1);
        if (!keepPieces) {
            return;
        }
        double gu = 1;
        double gv = 1;
        for (int k = 0; k < m; k++) {
            gu *= 1 - fu[k];
            gv *= 1 - fv[k];
        }
        gu = 1 - gu;
        gv = 1 - gv;
        if (constant) {
            store(u, v, gu, gu, -1);
            return;
        }
        int offset = coefs;
        ensureCoef(deg + 2);
        coef[coefs++] = deg;
        for (int i = 0; i <= deg; i++) {
            coef[coefs++] = i == 0 ? 1 - poly[0] : -poly[i];
        }
        store(u, v, gu, gv, offset);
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
        sort(cross, null, 1, nx - 1);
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
        if (keepPieces) {
            store(p, q, fp, fq, -1);
        }
    }

    private void store(double p, double q, double fp, double fq, int coefOffset) {
        if (pieces == pieceP.length) {
            int n = pieceP.length * 2;
            pieceP = Arrays.copyOf(pieceP, n);
            pieceQ = Arrays.copyOf(pieceQ, n);
            pieceFp = Arrays.copyOf(pieceFp, n);
            pieceFq = Arrays.copyOf(pieceFq, n);
            pieceCoef = Arrays.copyOf(pieceCoef, n);
        }
        pieceP[pieces] = p;
        pieceQ[pieces] = q;
        pieceFp[pieces] = fp;
        pieceFq[pieces] = fq;
        pieceCoef[pieces] = coefOffset;
        pieces++;
    }

    private void ensureCoef(int more) {
        if (coefs + more > coef.length) {
            coef = Arrays.copyOf(coef, Math.max(coef.length * 2, coefs + more));
        }
    }

    private double highest() {
        double top = 0;
        for (int i = 0; i < pieces; i++) {
            top = Math.max(top, Math.max(pieceFp[i], pieceFq[i]));
        }
        return top;
    }

    /**
     * Centre of mass of the maximum set: each maximal plateau weighted by its length; when the set
     * has no length (isolated peaks, or a curved piece touching the top only at its ends), the mean
     * of its distinct points.
     */
    private double meanOfMaxima() {
        double top = highest();
        if (!(top > 0)) {
            return Double.NaN;
        }
        double threshold = top * (1 - MAX_TOLERANCE);
        double length = 0;
        double weighted = 0;
        double pointSum = 0;
        int points = 0;
        double lastPoint = Double.NaN;
        for (int i = 0; i < pieces; i++) {
            double p = pieceP[i];
            double q = pieceQ[i];
            boolean atP = pieceFp[i] >= threshold;
            boolean atQ = pieceFq[i] >= threshold;
            if (atP && atQ && q > p && (pieceCoef[i] < 0 || polyValue(pieceCoef[i], 0.5) >= threshold)) {
                length += q - p;
                weighted += (q - p) * (0.5 * (p + q));
                continue;
            }
            if (atP && p != lastPoint) {
                pointSum += p;
                points++;
                lastPoint = p;
            }
            if (atQ && q != lastPoint) {
                pointSum += q;
                points++;
                lastPoint = q;
            }
        }
        if (length > 0) {
            return weighted / length;
        }
        return points > 0 ? pointSum / points : Double.NaN;
    }

    private double extremeMaximum(boolean leftmost) {
        double top = highest();
        if (!(top > 0)) {
            return Double.NaN;
        }
        double threshold = top * (1 - MAX_TOLERANCE);
        if (leftmost) {
            for (int i = 0; i < pieces; i++) {
                if (pieceFp[i] >= threshold) {
                    return pieceP[i];
                }
                if (pieceFq[i] >= threshold) {
                    return pieceQ[i];
                }
            }
        } else {
            for (int i = pieces - 1; i >= 0; i--) {
                if (pieceFq[i] >= threshold) {
                    return pieceQ[i];
                }
                if (pieceFp[i] >= threshold) {
                    return pieceP[i];
                }
            }
        }
        return Double.NaN;
    }

    /** The x that halves the area: found piece by piece, then solved in closed form (bisection on a polynomial piece). */
    private double centreOfArea() {
        if (!(area > 0)) {
            return Double.NaN;
        }
        double half = 0;
        for (int i = 0; i < pieces; i++) {
            half += pieceArea(i);
        }
        half *= 0.5;
        double before = 0;
        for (int i = 0; i < pieces; i++) {
            double a = pieceArea(i);
            if (before + a >= half && a > 0) {
                return inside(i, half - before);
            }
            before += a;
        }
        return pieceQ[pieces - 1];
    }

    private double pieceArea(int i) {
        double w = pieceQ[i] - pieceP[i];
        int c = pieceCoef[i];
        if (c < 0) {
            return w * (pieceFp[i] + pieceFq[i]) * 0.5;
        }
        return w * polyIntegral(c, 1);
    }

    /**
     * The polynomial piece at offset c at t ∈ [0, 1]. A PROBOR piece at the top at both ends and in the middle is
     * a plateau: 1 − g is log-concave, so equal at three points means constant (rounding of a computed clip value
     * can store a constant piece as a polynomial whose coefficients are not exactly 0).
     */
    private double polyValue(int c, double t) {
        int deg = (int) coef[c];
        double r = 0;
        for (int i = deg; i >= 0; i--) {
            r = r * t + coef[c + 1 + i];
        }
        return r;
    }

    /** ∫₀ˢ of the polynomial piece at offset c. */
    private double polyIntegral(int c, double s) {
        int deg = (int) coef[c];
        double r = 0;
        double sp = s;
        for (int i = 0; i <= deg; i++) {
            r += coef[c + 1 + i] * sp / (i + 1);
            sp *= s;
        }
        return r;
    }

    /** The x in piece i with r of the piece's area on its left. */
    private double inside(int i, double r) {
        double p = pieceP[i];
        double q = pieceQ[i];
        double w = q - p;
        int c = pieceCoef[i];
        if (c < 0) {
            double fp = pieceFp[i];
            double s = (pieceFq[i] - fp) / w; // slope
            double disc = Math.max(0, fp * fp + 2 * s * r);
            double d = 2 * r / (fp + Math.sqrt(disc)); // root of fp·d + s·d²/2 = r, cancellation-free
            return Math.min(q, p + d);
        }
        double lo = 0;
        double hi = 1;
        for (int k = 0; k < 200 && hi - lo > 0; k++) {
            double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) {
                break;
            }
            if (w * polyIntegral(c, mid) < r) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return p + w * (0.5 * (lo + hi));
    }

    private static void sort(double[] a, int[] owner, int from, int to) {
        for (int i = from + 1; i < to; i++) {
            double v = a[i];
            int o = owner == null ? 0 : owner[i];
            int k = i - 1;
            while (k >= from && a[k] > v) {
                a[k + 1] = a[k];
                if (owner != null) {
                    owner[k + 1] = owner[k];
                }
                k--;
            }
            a[k + 1] = v;
            if (owner != null) {
                owner[k + 1] = o;
            }
        }
    }
}
