package org.smas.coach.passes;

import java.util.Locale;
import java.util.function.Function;

/**
 * Which passes the coach plans, by {@code --pass-policy} name, each with the {@link PassRater} that judges its
 * pattern matches: {@link #DESIGN} is the pure pattern match of DESIGN.md §4 ({@link DesignPass}); {@link #SMART} plans
 * only the matches {@link WorthwhilePass} finds worth the risk (a lost pass costs more than it gains); {@link #RATED}
 * those that {@link PassRating}'s interception model expects to arrive and to gain ground. A new policy is one
 * rater class and one constant here.
 */
public enum PassPolicy {
    DESIGN(rules -> new DesignPass()),
    SMART(rules -> new WorthwhilePass()),
    /** The §4 match rated by {@link PassRating}'s interception model, with the rules' margin and line-up. */
    RATED(rules -> new PassRating(rules.marginS(), rules.lineUpDeg()));

    private final Function<PassRules, PassRater> rater;

    PassPolicy(Function<PassRules, PassRater> rater) {
        this.rater = rater;
    }

    /** This policy's rater under {@code rules}. */
    PassRater rater(PassRules rules) {
        return rater.apply(rules);
    }

    /** Parses {@code design}, {@code smart} or {@code rated} (any case). */
    public static PassPolicy parse(String text) {
        try {
            return valueOf(text.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException | NullPointerException e) {
            throw new IllegalArgumentException("pass policy must be design, smart or rated, got " + text);
        }
    }
}
