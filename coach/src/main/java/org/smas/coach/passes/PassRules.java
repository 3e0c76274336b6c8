package org.smas.coach.passes;

import java.util.Objects;

/**
 * How the coach passes: which §4 pattern matches become passes, how safe a rated pass must be, and how long a planned
 * pass may take.
 *
 * @param policy         which pattern matches become passes ({@link PassPolicy#DESIGN} = the pure §4 rule)
 * @param marginS        under {@link PassPolicy#RATED}: seconds every opponent must lose to the ball at every point up
 *                       to the catch ({@link PassRating})
 * @param lineUpDeg      under {@link PassPolicy#RATED}: largest angle (degrees) between the carrier's line to the ball
 *                       and the pass ({@link PassRating})
 * @param timeoutFrames  frames after which a planned pass is given up
 * @param cooldownFrames frames after a pass ends before another is planned
 */
public record PassRules(PassPolicy policy, double marginS, double lineUpDeg, int timeoutFrames, int cooldownFrames) {

    /**
     * −0.1 s, with a {@link #DEFAULT_LINE_UP_DEG 9°} line-up: an opponent may reach the path a tenth of a second before
     * the ball (the model has every robot run straight at top speed the moment the ball is kicked, which theirs do
     * not). With the sweeper kept in our half and the forward on the ball's line, measured on seeds 7001–7200 and
     * 6001–6100 (10 minutes): 5.5 passes a match, 95–96 % of them arriving, for 1.3–1.5 goals a match less than the
     * 0.1 s and 6° that give 2.8–3.0 passes a match (docs/PASSES.md, "Five passes a match").
     */
    public static final double DEFAULT_MARGIN_S = -0.1;
    /** See {@link #DEFAULT_MARGIN_S}; 6° with −0.1 s gave 3.8 passes a match on seeds 7001–7200. */
    public static final double DEFAULT_LINE_UP_DEG = 9;
    /** 4 s at 40 frames/s: time to line up behind the ball and roll it 0.5 m/s across half the field. */
    public static final int DEFAULT_TIMEOUT_FRAMES = 160;
    public static final int DEFAULT_COOLDOWN_FRAMES = 20;
    /** Margins beyond these are no rating: an opponent a second ahead of the ball has it, two seconds is never. */
    static final double MIN_MARGIN_S = -1;
    static final double MAX_MARGIN_S = 2;
    /** Line-ups beyond this are no pass from behind the ball. */
    static final double MAX_LINE_UP_DEG = 90;
    /** The rules a coach passes by unless told otherwise. */
    public static final PassRules DEFAULT = new PassRules(PassPolicy.RATED, DEFAULT_MARGIN_S, DEFAULT_LINE_UP_DEG,
            DEFAULT_TIMEOUT_FRAMES, DEFAULT_COOLDOWN_FRAMES);

    public PassRules {
        Objects.requireNonNull(policy, "policy");
        if (!(marginS >= MIN_MARGIN_S && marginS <= MAX_MARGIN_S)) {
            throw new IllegalArgumentException("pass margin must be " + MIN_MARGIN_S + ".." + MAX_MARGIN_S
                    + " seconds, got " + marginS);
        }
        if (!(lineUpDeg >= 0 && lineUpDeg <= MAX_LINE_UP_DEG)) {
            throw new IllegalArgumentException("pass line-up must be 0.0.." + MAX_LINE_UP_DEG + " degrees, got "
                    + lineUpDeg);
        }
        if (timeoutFrames < 1 || cooldownFrames < 0) {
            throw new IllegalArgumentException("pass timeout must be ≥ 1 frame and cool-down ≥ 0 frames");
        }
    }
}
