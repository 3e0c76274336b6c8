package org.smas.rcs.behaviour;

import org.smas.geom.Angles;
import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Getting behind the ball and pushing it along a chosen bearing: the shared skill of the driver, the passer
 * and the goalie's clearance.
 *
 * <p>Lined up (my bearing to the ball within π/10 of the aim bearing) and close → push: head at the ball,
 * steering a little to the side away from the aim so the contact swings the ball towards it. Otherwise go
 * (with avoidance) to the point 1.8 R behind the ball on the aim line; when I am in front of or beside the
 * ball, first swing round it on my side so I do not knock it the wrong way.
 */
final class BallControl {
    static final double R = Field.ROBOT_RADIUS;
    /** Distance of the approach point behind the ball (TeamBots DTeam: 0.108). */
    static final double BEHIND = 1.8 * R;
    /** Lined-up tolerance of the bearing to the ball against the aim bearing. */
    static final double LINED_UP = Math.PI / 10;
    /** The ball counts as close for pushing within this distance. */
    static final double CLOSE = 4 * R;
    /** Fraction of the lined-up error steered to the opposite side while pushing. */
    private static final double PUSH_GAIN = 0.5;
    /** Sideways offset of the swing point round the ball. */
    private static final double SWING = 2.5 * R;
    /** The sim lets a robot kick when the ball centre is within 0.02 of the kick spot; allow a little motion. */
    static final double KICK_REACH = Field.BALL_RADIUS + 0.012;

    /** Slowest push: while turning onto the push line. */
    private static final double MIN_PUSH_SPEED = 0.1;
    /** Slowest approach to the point behind the ball (slowing down there avoids overshooting it). */
    private static final double MIN_APPROACH_SPEED = 0.6;

    /**
     * Mean turn the simulator's ball noise gives every kick (uniform 0..0.1 rad, always counter-clockwise; a
     * rotation by π keeps the sense, so the same holds in the team frame): kicks aim this much clockwise.
     */
    static final double KICK_BIAS = 0.05;

    private final ObstacleAvoidance avoidance;

    BallControl(ObstacleAvoidance avoidance) {
        this.avoidance = avoidance;
    }

    /**
     * Brings the ball along {@code aimBearing} (team frame, from the ball). Returns true when lined up and
     * pushing (then the caller may decide to kick).
     */
    boolean dribble(WorldView w, double aimBearing, Move out) {
        return dribble(w, aimBearing, LINED_UP, out);
    }

    /** As {@link #dribble(WorldView, double, Move)} with a chosen lined-up tolerance (a pass needs it tight). */
    boolean dribble(WorldView w, double aimBearing, double linedUp, Move out) {
        Vec2 ball = w.ball();
        double ballBearing = ball.t();
        double error = Angles.normalize(aimBearing - ballBearing);
        if (ball.r() < CLOSE && Math.abs(error) < linedUp) {
            double heading = Angles.normalize(ballBearing - PUSH_GAIN * error);
            // facing well away from the push, turn (almost) on the spot first, or the ball is knocked astray
            double turn = Math.abs(Angles.difference(heading, w.heading()));
            double speed = turn >= Math.PI / 4 ? MIN_PUSH_SPEED : Math.max(MIN_PUSH_SPEED, StrictMath.cos(2 * turn));
            out.set(heading, speed, false);
            return true;
        }
        double ux = StrictMath.cos(aimBearing);
        double uy = StrictMath.sin(aimBearing);
        // me relative to the ball
        double mx = -ball.x();
        double my = -ball.y();
        double along = mx * ux + my * uy;
        Vec2 target;
        if (along > -R) {
            double side = ux * my - uy * mx >= 0 ? 1 : -1;
            target = new Vec2(ball.x() - side * uy * SWING - ux * R, ball.y() + side * ux * SWING - uy * R);
        } else {
            target = new Vec2(ball.x() - ux * BEHIND, ball.y() - uy * BEHIND);
        }
        Vec2 clamped = clampToField(w, target);
        avoidance.goTo(w, clamped, Math.max(MIN_APPROACH_SPEED, arrivalSpeed(clamped.r())), out);
        return false;
    }

    /** Whether the ball is (about) at my kick spot, centre + 0.06 along my heading. */
    static boolean ballAtKicker(WorldView w) {
        double kx = Field.ROBOT_RADIUS * StrictMath.cos(w.heading());
        double ky = Field.ROBOT_RADIUS * StrictMath.sin(w.heading());
        double dx = w.ball().x() - kx;
        double dy = w.ball().y() - ky;
        return dx * dx + dy * dy <= KICK_REACH * KICK_REACH;
    }

    /**
     * Whether a ball kicked from {@code ball} by a robot heading {@code heading} enters their goal mouth (no
     * bounces), allowing for the kick's mean counter-clockwise turn.
     */
    static boolean rayHitsTheirGoal(Vec2 ball, double heading) {
        heading += KICK_BIAS;
        double c = StrictMath.cos(heading);
        if (c <= 1e-6) {
            return false;
        }
        double run = Field.HALF_LENGTH - ball.x();
        double y = ball.y() + StrictMath.tan(heading) * run;
        // the kick leaves anywhere within ±0.05 rad of the mean: keep that spread inside the mouth too
        double spread = KICK_BIAS * run / c;
        return Math.abs(y) < Field.GOAL_HALF_WIDTH - Field.BALL_RADIUS - spread;
    }

    /** A point (vector from me) moved inside the area robot centres can reach. */
    static Vec2 clampToField(WorldView w, Vec2 target) {
        double maxX = Field.HALF_LENGTH - R;
        double maxY = Field.HALF_WIDTH - R;
        double ax = w.me().x() + target.x();
        double ay = w.me().y() + target.y();
        if (Math.abs(ax) <= maxX && Math.abs(ay) <= maxY) {
            return target;
        }
        ax = Math.max(-maxX, Math.min(maxX, ax));
        ay = Math.max(-maxY, Math.min(maxY, ay));
        return new Vec2(ax - w.me().x(), ay - w.me().y());
    }

    /** Speed that slows down on arrival so a robot parks on a point instead of circling it. */
    static double arrivalSpeed(double distance) {
        return Math.min(1, distance / (3 * R));
    }
}
