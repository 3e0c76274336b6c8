package org.smas.coach;

import java.util.Objects;

/**
 * How the coach passes: which §4 pattern matches become passes, how safe a rated pass must be, and how long a planned
 * pass may take.
 *
 * @param policy         which pattern matches become passes ({@link PassPolicy#DESIGN} = the pure §4 rule)
 * @param marginS        under {@link PassPolicy#RATED}: seconds every opponent must lose to the ball at every point up
 *                       to the catch ({@link PassRating})
 * @param timeoutFrames  frames after which a planned pass is given up
 * @param cooldownFrames frames after a pass ends before another is planned
 */
public record PassRules(PassPolicy policy, double marginS, int timeoutFrames, int cooldownFrames) {

    /**
     * 0.1 s: measured on seeds 5001–5200 (10 minutes), 0.05 s and 0 s gave more passes, as many of them arrived, and
     * 1.2–1.9 goals a match less (docs/PASSES.md).
     */
    public static final double DEFAULT_MARGIN_S = 0.1;
    /** 4 s at 40 frames/s: time to line up behind the ball and roll it 0.5 m/s across half the field. */
    public static final int DEFAULT_TIMEOUT_FRAMES = 160;
    public static final int DEFAULT_COOLDOWN_FRAMES = 20;
    /** Margins beyond these are no rating: an opponent a second ahead of the ball has it, two seconds is never. */
    static final double MIN_MARGIN_S = -1;
    static final double MAX_MARGIN_S = 2;

    public PassRules {
        Objects.requireNonNull(policy, "policy");
        if (!(marginS >= MIN_MARGIN_S && marginS <= MAX_MARGIN_S)) {
            throw new IllegalArgumentException("pass margin must be " + MIN_MARGIN_S + ".." + MAX_MARGIN_S
                    + " seconds, got " + marginS);
        }
        if (timeoutFrames < 1 || cooldownFrames < 0) {
            throw new IllegalArgumentException("pass timeout must be ≥ 1 frame and cool-down ≥ 0 frames");
        }
    }
}
