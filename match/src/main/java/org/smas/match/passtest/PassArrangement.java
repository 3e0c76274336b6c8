package org.smas.match.passtest;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.smas.sim.series.Situation;

/**
 * Who stands where in a {@link PassScenario}: our ball driver is the carrier, our center the receiver, the first
 * field opponents play, their goalie (the east robot whose id mod 5 is 0) keeps its goal; our other three and
 * their unused field players are parked away from the play, frozen.
 */
final class PassArrangement {
    /** Our carrier: the ball driver. */
    static final int CARRIER = 8;
    /** Our receiver: the center. */
    static final int RECEIVER = 9;
    /** Their goalie, active in its goal. */
    static final int THEIR_GOALIE = 15;
    /** Their field players, the first ones active. */
    static final int FIRST_OPPONENT = 11;
    /** Time the coach and carrier get to make the pass before the scenario counts as not kicked. */
    static final double KICK_WITHIN_S = 6;
    private static final double[][] PARKED_OURS = {{-1.3, 0}, {-1.15, -0.5}, {-1.15, 0.5}};
    private static final int[] PARKED_OUR_IDS = {10, 6, 7};
    private static final double[][] PARKED_THEIRS = {{-1.0, -0.65}, {-1.0, 0.65}, {-0.85, -0.3}, {-0.85, 0.3}};

    private PassArrangement() {
    }

    /** The simulator's situation for the scenario (its ball noise seeded by series seed and number). */
    static Situation of(PassScenario sc) {
        List<Situation.Placement> robots = new ArrayList<>();
        Set<Integer> frozen = new HashSet<>();
        robots.add(new Situation.Placement(CARRIER, sc.carrierX(), sc.carrierY(), sc.bearing()));
        robots.add(new Situation.Placement(RECEIVER, sc.receiverX(), sc.receiverY(), sc.bearing() + Math.PI));
        for (int i = 0; i < PARKED_OUR_IDS.length; i++) {
            robots.add(new Situation.Placement(PARKED_OUR_IDS[i], PARKED_OURS[i][0], PARKED_OURS[i][1], 0));
            frozen.add(PARKED_OUR_IDS[i]);
        }
        int parked = 0;
        for (int id = FIRST_OPPONENT; id < THEIR_GOALIE; id++) {
            int i = id - FIRST_OPPONENT;
            if (i < sc.opponents().size()) {
                double[] o = sc.opponents().get(i);
                robots.add(new Situation.Placement(id, o[0], o[1],
                        Math.atan2(sc.ballY() - o[1], sc.ballX() - o[0])));
            } else {
                double[] p = PARKED_THEIRS[parked++];
                robots.add(new Situation.Placement(id, p[0], p[1], Math.PI));
                frozen.add(id);
            }
        }
        robots.add(new Situation.Placement(THEIR_GOALIE, PassScenario.GOALIE_X, PassScenario.GOALIE_Y, Math.PI));
        return new Situation(sc.number(), sc.seed() * 100_000 + sc.number(), sc.ballX(), sc.ballY(), robots, frozen,
                KICK_WITHIN_S);
    }
}
