package smasteams;

import EDU.gatech.cc.is.abstractrobot.BallSensor;
import EDU.gatech.cc.is.abstractrobot.ControlSystemSS;
import EDU.gatech.cc.is.abstractrobot.GoalSensor;
import EDU.gatech.cc.is.abstractrobot.KickActuator;
import EDU.gatech.cc.is.abstractrobot.KinSensor;
import EDU.gatech.cc.is.abstractrobot.SimpleInterface;
import EDU.gatech.cc.is.util.Vec2;

/**
 * Man-marking: the goalie holds its line, the player nearest the ball drives it at the goal, and every other
 * player marks one opponent — the n-th nearest to our goal — standing goal-side of it.
 *
 * <p>It reaches the robot through casts to the interfaces that declare each method, so its class file names
 * {@code BallSensor.getBall}, {@code KinSensor.getTeammates}, {@code SimpleInterface.setSpeed}…, as TeamBots'
 * shipped binaries do.
 */
public class ManMarking extends ControlSystemSS {
    private static final double MARK_GAP = 0.15;
    private static final double BEHIND = 0.10;

    private BallSensor ballSensor;
    private GoalSensor goals;
    private KinSensor kin;
    private KickActuator kicker;
    private SimpleInterface body;
    private int me;

    @Override
    public void Configure() {
        ballSensor = (BallSensor) abstract_robot;
        goals = (GoalSensor) abstract_robot;
        kin = (KinSensor) abstract_robot;
        kicker = (KickActuator) abstract_robot;
        body = (SimpleInterface) abstract_robot;
        me = kin.getPlayerNumber(-1);
    }

    @Override
    public int TakeStep() {
        long t = body.getTime();
        Vec2 ball = ballSensor.getBall(t);
        Vec2 ourGoal = goals.getOurGoal(t);
        Vec2 theirGoal = goals.getOpponentsGoal(t);
        Vec2 target;
        if (me == 0) {
            target = guardLine(ball, ourGoal);
            body.setDisplayString("keeper");
        } else if (nearestToBall(ball, kin.getTeammates(t))) {
            target = attack(ball, theirGoal);
            body.setDisplayString("ball");
        } else {
            target = mark(kin.getOpponents(t), ourGoal, ball);
            body.setDisplayString("marks " + me);
        }
        body.setSteerHeading(t, target.t);
        body.setSpeed(t, Math.min(1.0, target.r * 5));
        if (kicker.canKick(t) && Math.abs(angle(body.getSteerHeading(t), theirGoal.t)) < Math.PI / 4) {
            kicker.kick(t);
        }
        return CSSTAT_OK;
    }

    /** A point on the line from our goal to the ball, a little in front of the goal. */
    private static Vec2 guardLine(Vec2 ball, Vec2 ourGoal) {
        Vec2 goalToBall = new Vec2(ball.x - ourGoal.x, ball.y - ourGoal.y);
        goalToBall.setr(Math.min(0.12, goalToBall.r));
        return new Vec2(ourGoal.x + goalToBall.x, ourGoal.y + goalToBall.y);
    }

    private static boolean nearestToBall(Vec2 ball, Vec2[] mates) {
        for (Vec2 m : mates) {
            double dx = ball.x - m.x;
            double dy = ball.y - m.y;
            if (Math.sqrt(dx * dx + dy * dy) < ball.r - 0.02) {
                return false;
            }
        }
        return true;
    }

    /** Behind the ball on the line from their goal; straight at the ball once lined up. */
    private static Vec2 attack(Vec2 ball, Vec2 theirGoal) {
        Vec2 ballToGoal = new Vec2(theirGoal.x - ball.x, theirGoal.y - ball.y);
        if (Math.abs(angle(ball.t, ballToGoal.t)) < Math.PI / 8) {
            return ball;
        }
        ballToGoal.setr(-BEHIND);
        return new Vec2(ball.x + ballToGoal.x, ball.y + ballToGoal.y);
    }

    /** Goal-side of the opponent of our rank by distance to our goal (their goalie is never marked). */
    private Vec2 mark(Vec2[] opponents, Vec2 ourGoal, Vec2 ball) {
        if (opponents.length == 0) {
            return new Vec2(ourGoal.x * 0.5 + ball.x * 0.5, ourGoal.y * 0.5 + ball.y * 0.5);
        }
        Vec2[] sorted = opponents.clone();
        java.util.Arrays.sort(sorted, (a, b) -> Double.compare(dist(a, ourGoal), dist(b, ourGoal)));
        Vec2 man = sorted[Math.min(me - 1, sorted.length - 1)];
        Vec2 toGoal = new Vec2(ourGoal.x - man.x, ourGoal.y - man.y);
        toGoal.setr(MARK_GAP);
        return new Vec2(man.x + toGoal.x, man.y + toGoal.y);
    }

    private static double dist(Vec2 a, Vec2 b) {
        double dx = a.x - b.x;
        double dy = a.y - b.y;
        return Math.sqrt(dx * dx + dy * dy);
    }

    private static double angle(double from, double to) {
        double d = to - from;
        while (d > Math.PI) {
            d -= 2 * Math.PI;
        }
        while (d < -Math.PI) {
            d += 2 * Math.PI;
        }
        return d;
    }
}
