package org.smas.coach.passes;

import java.util.Arrays;
import java.util.function.IntPredicate;
import org.smas.coach.roles.RoleBook;
import org.smas.coach.world.WorldModel;
import org.smas.geom.BallPhysics;
import org.smas.geom.Field;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Strategy;

/**
 * Support play (the design's team strategy assist, {@code GS 5 carrier}): while we control the ball, one or two
 * teammates get open where the carrier can pass to them (team-relative coordinates, we attack +x). Spots are
 * drawn from a fan ahead of the ball, within a pass the ball makes with pace, and rated with the same
 * {@link InterceptionModel} as the pass itself, so the coach sends a supporter where it would later pass to it:
 * <ul>
 *   <li>the §4 pattern must allow a pass there (ahead of the ball, good position, clear passing area; their keeper
 *       in its goal area exempt, as under the rated policy);</li>
 *   <li>every opponent must lose time to the ball on the way, and the more the better;</li>
 *   <li>nearer their goal is better; so is a spot the supporter reaches soon;</li>
 *   <li>spots stay off the carrier's own line to their goal (it may dribble or shoot there) and apart from
 *       each other.</li>
 * </ul>
 * Supporters are the ball driver and the center or forward, not the carrier.
 */
final class SupportPlanner {
    /** Pass lengths the fan of candidate spots covers. */
    static final double[] DISTANCES = {0.35, 0.45, 0.55, 0.65, 0.75};
    /** Directions from the ball (degrees from straight at their goal line). */
    static final double MAX_ANGLE_DEG = 75;
    static final double ANGLE_STEP_DEG = 15;
    /** Spots stay this far inside the walls, where a robot can stand and receive. */
    static final double WALL_MARGIN = 0.12;
    /** Clearance from the segment ball → their goal centre. */
    static final double LINE_CLEARANCE = 0.15;
    /** Two spots at least this far apart. */
    static final double SPOT_SEPARATION = 0.4;
    /** Ratings: seconds of interception margin count up to this. */
    static final double MARGIN_CAP_S = 0.8;
    /** Weight (per unit) of getting nearer their goal, against seconds of margin. */
    static final double GOAL_WEIGHT = 1.0;
    /** Weight (per second) of the supporter's run to the spot. */
    static final double RUN_WEIGHT = 0.3;
    /** A spot where an opponent keeps less than this margin is not worth going to. */
    static final double MIN_MARGIN_S = 0.0;
    /** No support play while the ball is this deep in our half: there the team defends. */
    static final double MIN_BALL_X = -0.9;

    /**
     * The roles that may support: the ball driver and the center or forward. The goalie and the backup stay home,
     * and the offside player keeps blocking their keeper (measured: sending it costs goals).
     */
    static final int SUPPORT_ROLES = (1 << Strategy.DRIVE_BALL) | (1 << Strategy.CENTER) | (1 << Strategy.FORWARD);

    /** One supporter's spot (team-relative), with its rating. */
    record Spot(int slot, double x, double y, double score) {
    }

    private static final Spot[] NONE = new Spot[0];

    private final int wanted;
    /** Scratch for {@link #plan}: the slots already given a spot, and the spots chosen so far. */
    private final boolean[] taken = new boolean[ObjectIds.TEAM_SIZE];
    private final Spot[] chosen;

    /** @param wanted how many supporters at most (0 = no support play) */
    SupportPlanner(int wanted) {
        if (wanted < 0 || wanted > 3) {
            throw new IllegalArgumentException("supporters must be 0..3, got " + wanted);
        }
        this.wanted = wanted;
        this.chosen = new Spot[wanted];
    }

    int wanted() {
        return wanted;
    }

    /**
     * Spots for up to {@link #wanted()} supporters, best first; empty when we do not control the ball or it is
     * deep in our half. {@code eligible} says which of our slots may be sent (e.g. those with a live permit).
     */
    Spot[] plan(WorldModel world, RoleBook roles, IntPredicate eligible) {
        if (wanted == 0 || !world.ballKnown() || !world.weControlBall() || world.ballX() < MIN_BALL_X) {
            return NONE;
        }
        int carrier = world.ourNearestToBall();
        Arrays.fill(taken, false);
        int n = 0;
        double bx = world.ballX(), by = world.ballY();
        while (n < wanted) {
            Spot best = null;
            for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
                int id = world.ourId(s);
                if (s == carrier || taken[s] || !world.ourKnown(s) || !eligible.test(id)) {
                    continue;
                }
                int role = roles.role(id);
                if ((SUPPORT_ROLES & (1 << role)) == 0) {
                    continue;
                }
                Spot spot = bestSpotFor(world, s, carrier, bx, by, chosen, n);
                if (spot != null && (best == null || spot.score() > best.score())) {
                    best = spot;
                }
            }
            if (best == null) {
                break;
            }
            taken[best.slot()] = true;
            chosen[n++] = best;
        }
        return Arrays.copyOf(chosen, n);
    }

    private static Spot bestSpotFor(WorldModel world, int slot, int carrier, double bx, double by, Spot[] others,
                                    int otherCount) {
        Spot best = null;
        double sx = world.ourX(slot), sy = world.ourY(slot);
        for (double d : DISTANCES) {
            for (double a = -MAX_ANGLE_DEG; a <= MAX_ANGLE_DEG + 1e-9; a += ANGLE_STEP_DEG) {
                double rad = Math.toRadians(a);
                double x = bx + d * Math.cos(rad), y = by + d * Math.sin(rad);
                double run = distance(x - sx, y - sy) / BallPhysics.ROBOT_SPEED;
                double base = -GOAL_WEIGHT * distance(Field.HALF_LENGTH - x, y) - RUN_WEIGHT * run;
                // the interception model is the costly part: skip spots that cannot beat the best even at full margin
                if ((best != null && base + MARGIN_CAP_S <= best.score()) || !standable(x, y)
                        || nearOthers(x, y, others, otherCount) || onCarrierLine(bx, by, x, y)
                        || !PassPlanner.goodPosition(world, x, y, true)
                        || !PassPlanner.clearPassingArea(world, bx, by, x, y, true)) {
                    continue;
                }
                InterceptionModel.Lane lane = InterceptionModel.lane(world, bx, by, x, y, x, y, carrier, slot,
                        InterceptionModel.KICK_DELAY_S);
                if (lane == null || lane.marginS() < MIN_MARGIN_S) {
                    continue;
                }
                double score = base + Math.min(lane.marginS(), MARGIN_CAP_S);
                if (best == null || score > best.score()) {
                    best = new Spot(slot, x, y, score);
                }
            }
        }
        return best;
    }

    private static double distance(double dx, double dy) {
        return Math.sqrt(dx * dx + dy * dy);
    }

    private static boolean standable(double x, double y) {
        return Math.abs(x) < Field.HALF_LENGTH - WALL_MARGIN && Math.abs(y) < Field.HALF_WIDTH - WALL_MARGIN;
    }

    private static boolean nearOthers(double x, double y, Spot[] others, int n) {
        for (int i = 0; i < n; i++) {
            if (distance(others[i].x() - x, others[i].y() - y) < SPOT_SEPARATION) {
                return true;
            }
        }
        return false;
    }

    /** Whether (x, y) is within {@link #LINE_CLEARANCE} of the segment from the ball to their goal centre. */
    private static boolean onCarrierLine(double bx, double by, double x, double y) {
        double dx = Field.HALF_LENGTH - bx, dy = -by;
        double len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((x - bx) * dx + (y - by) * dy) / len2));
        return distance(x - bx - t * dx, y - by - t * dy) < LINE_CLEARANCE;
    }
}
