package smasteams;

import EDU.gatech.cc.is.abstractrobot.ControlSystemSS;
import EDU.gatech.cc.is.util.Vec2;

/**
 * Fast break: two defenders and the goalie win the ball and clear it long at once; two forwards wait high up
 * the field in lanes they pick at random ({@code Math.random()}) and chase whatever reaches their half.
 *
 * <p>Like some TeamBots teams it keeps team state in static fields (the side it plays, the current lanes),
 * written by every robot: two sides sharing one class would spoil each other's, unless each has its own loader.
 */
public class FastBreak extends ControlSystemSS {
    /** +1 when we attack east, −1 west; written by every robot in Configure. */
    static int attack;
    /** The forwards' lanes (y), redrawn now and then by player 3. */
    static double[] lanes = {0.3, -0.3};
    private static final long LANE_MS = 4000;

    private int me;
    private long lastDraw = -LANE_MS;

    @Override
    public void Configure() {
        attack = abstract_robot.getOurGoal(0).x < 0 ? 1 : -1;
        me = abstract_robot.getPlayerNumber(0);
    }

    @Override
    public int TakeStep() {
        long t = abstract_robot.getTime();
        Vec2 ball = abstract_robot.getBall(t);
        Vec2 me2 = abstract_robot.getPosition(t);
        double ballX = me2.x + ball.x;
        boolean ballInTheirHalf = ballX * attack > 0;
        Vec2 go;
        String role;
        if (me >= 3) {
            if (me == 3 && t - lastDraw >= LANE_MS) {
                lastDraw = t;
                lanes[0] = 0.15 + 0.4 * Math.random();
                lanes[1] = -0.15 - 0.4 * Math.random();
            }
            role = "fwd";
            go = ballInTheirHalf ? ball : to(me2, attack * 0.75, lanes[me - 3]);
        } else if (me == 0) {
            role = "gk";
            go = ballX * attack < -0.9 ? ball : to(me2, attack * -1.25, clamp(me2.y + ball.y, 0.2));
        } else {
            role = "def";
            go = ballInTheirHalf ? to(me2, attack * -0.4, me == 1 ? 0.3 : -0.3) : ball;
        }
        abstract_robot.setSteerHeading(t, go.t);
        abstract_robot.setSpeed(t, go.r > 0.03 ? 1.0 : 0.0);
        if (abstract_robot.canKick(t) && Math.cos(abstract_robot.getSteerHeading(t)) * attack > 0.3) {
            abstract_robot.kick(t);
        }
        abstract_robot.setDisplayString((attack > 0 ? "W-" : "E-") + role);
        return CSSTAT_OK;
    }

    private static Vec2 to(Vec2 from, double x, double y) {
        return new Vec2(x - from.x, y - from.y);
    }

    private static double clamp(double v, double limit) {
        return Math.max(-limit, Math.min(limit, v));
    }
}
