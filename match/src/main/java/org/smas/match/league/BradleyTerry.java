package org.smas.match.league;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.TreeMap;

/**
 * Ratings of a league's teams by the Bradley–Terry model: team i beats team j with probability
 * p_i / (p_i + p_j), a draw counted as half a win to each. Printed on an Elo-like scale, 1500 + 400 log₁₀ p_i
 * with the mean rating 1500, so a gap of 400 means ten to one.
 *
 * <p>Why Bradley–Terry and not Elo: Elo updates match by match, so its ratings depend on the order the matches
 * are fed in, and a league's matches end in any order with {@code --jobs} and across shards. The Bradley–Terry
 * fit uses all matches at once (the maximum-likelihood strengths, found by Hunter's MM algorithm, 2004), so the
 * same matches always give the same ratings. Each pair that met is also credited one virtual drawn match, which
 * keeps the fit finite when a team won or lost every match (the plain maximum likelihood then does not exist)
 * and pulls small samples a little towards equal strength.
 *
 * <p>The 95 % interval is a percentile bootstrap over seeds: the league's seeds are drawn with replacement, each
 * drawn seed bringing all its matches (the same seed's matches belong together), and the model is fitted again,
 * {@value #RESAMPLES} times from a random stream of fixed seed, so a report is reproduced byte for byte.
 */
final class BradleyTerry {
    public static final double ANCHOR = 1500;
    public static final double SCALE = 400;
    /** Virtual drawn matches credited to each pair that met. */
    public static final double PRIOR_DRAWS = 1;
    public static final int RESAMPLES = 1000;
    public static final long BOOTSTRAP_SEED = 25;
    private static final int MAX_ITERATIONS = 100_000;
    private static final double TOLERANCE = 1e-12;

    private BradleyTerry() {
    }

    /** A percentile interval of a rating. */
    public record Interval(double low, double high) {
    }

    /** Each team's rating (NaN for a team without a match) and its 95 % interval (null when none). */
    public record Ratings(double[] rating, List<Interval> ci) {
    }

    /**
     * The maximum-likelihood ratings of {@code wins[i][j]} (i's wins over j, draws as halves) in {@code games[i][j]}
     * matches (symmetric) by the MM iteration p_i ← W_i / Σ_j n_ij / (p_i + p_j), on the Elo-like scale. Every
     * team with a match needs a win (the prior's virtual draws give one). Teams without a match get NaN.
     */
    public static double[] fit(double[][] wins, double[][] games) {
        int n = wins.length;
        double[] total = new double[n];
        boolean[] rated = new boolean[n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                total[i] += wins[i][j];
                rated[i] |= games[i][j] > 0;
            }
            if (rated[i] && !(total[i] > 0)) {
                throw new IllegalArgumentException("team " + i + " has no win: its strength would be zero");
            }
        }
        double[] p = new double[n];
        Arrays.fill(p, 1);
        for (int it = 0; it < MAX_ITERATIONS; it++) {
            double[] next = new double[n];
            for (int i = 0; i < n; i++) {
                if (!rated[i]) {
                    continue;
                }
                double d = 0;
                for (int j = 0; j < n; j++) {
                    if (j != i && games[i][j] > 0) {
                        d += games[i][j] / (p[i] + p[j]);
                    }
                }
                next[i] = total[i] / d;
            }
            normalise(next, rated);
            double change = 0;
            for (int i = 0; i < n; i++) {
                if (rated[i]) {
                    change = Math.max(change, Math.abs(Math.log(next[i] / p[i])));
                }
            }
            p = next;
            if (change < TOLERANCE) {
                break;
            }
        }
        double[] rating = new double[n];
        for (int i = 0; i < n; i++) {
            rating[i] = rated[i] ? ANCHOR + SCALE * Math.log10(p[i]) : Double.NaN;
        }
        return rating;
    }

    /** Geometric mean 1 over the rated teams: the ratings' mean is then the anchor. */
    private static void normalise(double[] p, boolean[] rated) {
        double logSum = 0;
        int count = 0;
        for (int i = 0; i < p.length; i++) {
            if (rated[i]) {
                logSum += Math.log(p[i]);
                count++;
            }
        }
        double scale = Math.exp(-logSum / Math.max(1, count));
        for (int i = 0; i < p.length; i++) {
            p[i] *= scale;
        }
    }

    /** The teams' ratings over the played matches, with the bootstrap intervals. */
    public static Ratings rate(List<LeagueTeam> teams, List<Played> played) {
        int n = teams.size();
        TreeMap<Long, double[][][]> bySeed = new TreeMap<>();
        for (Played p : played) {
            double[][][] m = bySeed.computeIfAbsent(p.fixture().seed(), s -> new double[][][]{new double[n][n],
                    new double[n][n]});
            int w = teams.indexOf(p.fixture().west());
            int e = teams.indexOf(p.fixture().east());
            double westScore = Integer.signum(p.outcome().goalsWest() - p.outcome().goalsEast()) * 0.5 + 0.5;
            m[0][w][e] += westScore;
            m[0][e][w] += 1 - westScore;
            m[1][w][e]++;
            m[1][e][w]++;
        }
        List<double[][][]> seeds = new ArrayList<>(bySeed.values());
        double[] rating = fitWithPrior(seeds, null, n);
        List<Interval> ci = new ArrayList<>();
        if (seeds.isEmpty()) {
            for (int i = 0; i < n; i++) {
                ci.add(null);
            }
            return new Ratings(rating, ci);
        }
        SplittableRandom rnd = new SplittableRandom(BOOTSTRAP_SEED);
        double[][] samples = new double[n][RESAMPLES];
        int[] draw = new int[seeds.size()];
        for (int r = 0; r < RESAMPLES; r++) {
            for (int k = 0; k < draw.length; k++) {
                draw[k] = rnd.nextInt(draw.length);
            }
            double[] again = fitWithPrior(seeds, draw, n);
            for (int i = 0; i < n; i++) {
                samples[i][r] = again[i];
            }
        }
        for (int i = 0; i < n; i++) {
            ci.add(Double.isNaN(rating[i]) ? null : percentiles(samples[i]));
        }
        return new Ratings(rating, ci);
    }

    /** The fit of the seeds {@code draw} names (all seeds once when null), with the prior's virtual draws. */
    private static double[] fitWithPrior(List<double[][][]> seeds, int[] draw, int n) {
        double[][] wins = new double[n][n];
        double[][] games = new double[n][n];
        int count = draw == null ? seeds.size() : draw.length;
        for (int k = 0; k < count; k++) {
            double[][][] m = seeds.get(draw == null ? k : draw[k]);
            for (int i = 0; i < n; i++) {
                for (int j = 0; j < n; j++) {
                    wins[i][j] += m[0][i][j];
                    games[i][j] += m[1][i][j];
                }
            }
        }
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                if (games[i][j] > 0) {
                    wins[i][j] += PRIOR_DRAWS / 2;
                    games[i][j] += PRIOR_DRAWS;
                }
            }
        }
        return fit(wins, games);
    }

    /** The 2.5th and 97.5th percentiles, by the convention of the tournaments' bootstrap. */
    private static Interval percentiles(double[] values) {
        // a resample without any match of the team (possible only when matches failed) says nothing of it
        double[] v = Arrays.stream(values).filter(x -> !Double.isNaN(x)).sorted().toArray();
        if (v.length == 0) {
            return null;
        }
        int lo = (int) Math.floor(0.025 * v.length);
        int hi = Math.min(v.length - 1, (int) Math.ceil(0.975 * v.length) - 1);
        return new Interval(v[lo], v[hi]);
    }
}
