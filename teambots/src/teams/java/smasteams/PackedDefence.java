package smasteams;

import EDU.gatech.cc.is.abstractrobot.ControlSystemSS;
import EDU.gatech.cc.is.abstractrobot.SocSmall;
import EDU.gatech.cc.is.clay.NodeBoolean;
import EDU.gatech.cc.is.clay.NodeVec2;
import EDU.gatech.cc.is.clay.b_CanKick_r;
import EDU.gatech.cc.is.clay.i_Merge_ba;
import EDU.gatech.cc.is.clay.v_Average_vv;
import EDU.gatech.cc.is.clay.v_Avoid_va;
import EDU.gatech.cc.is.clay.v_Ball_r;
import EDU.gatech.cc.is.clay.v_LinearAttraction_v;
import EDU.gatech.cc.is.clay.v_OurGoal_r;
import EDU.gatech.cc.is.clay.v_Select_vai;
import EDU.gatech.cc.is.clay.v_StaticWeightedSum_va;
import EDU.gatech.cc.is.clay.v_Swirl_vv;
import EDU.gatech.cc.is.clay.v_TheirGoal_r;
import EDU.gatech.cc.is.clay.va_Teammates_r;
import EDU.gatech.cc.is.util.Vec2;

/**
 * Packed defence, as a Clay behaviour graph (the style of TeamBots' Schema teams, overriding the lower-case
 * {@code configure()}/{@code takeStep()}): everyone packs the space between our goal and the ball, spread by
 * teammate avoidance; a player near the ball gets behind it, circling round it goal-side, and kicks when it
 * faces their goal.
 */
public class PackedDefence extends ControlSystemSS {
    private NodeVec2 steering;
    private NodeBoolean kick;
    private i_Merge_ba state;

    @Override
    public void configure() {
        v_Ball_r ball = new v_Ball_r(abstract_robot);
        v_OurGoal_r ourGoal = new v_OurGoal_r(abstract_robot);
        v_TheirGoal_r theirGoal = new v_TheirGoal_r(abstract_robot);
        va_Teammates_r mates = new va_Teammates_r(abstract_robot);
        NodeBoolean close = new NodeBoolean() {
            @Override
            public boolean Value(long t) {
                return ball.Value(t).r < 0.25;
            }
        };
        boolean keeper = abstract_robot.getPlayerNumber(-1) == 0;
        // packed: a point a third (keeper: a tenth) of the way from our goal to the ball
        NodeVec2 pack = new v_Average_vv(ourGoal, keeper ? new v_Average_vv(ourGoal, new v_Average_vv(ourGoal, ball))
                : new v_Average_vv(ourGoal, ball));
        v_StaticWeightedSum_va hold = new v_StaticWeightedSum_va();
        hold.embedded[0] = new v_LinearAttraction_v(0.2, 0.02, pack);
        hold.weights[0] = 1.0;
        hold.embedded[1] = new v_Avoid_va(0.3, 0.13, mates);
        hold.weights[1] = 0.7;
        // challenge: to the spot just behind the ball on the line from their goal, circling round the ball on
        // our goal's side when it lies between us and our goal
        NodeVec2 behindBall = new NodeVec2() {
            @Override
            public Vec2 Value(long t) {
                Vec2 b = ball.Value(t);
                Vec2 g = theirGoal.Value(t);
                Vec2 spot = new Vec2(b.x - g.x, b.y - g.y);
                spot.setr(SocSmall.RADIUS + 0.03);
                spot.add(b);
                return spot;
            }
        };
        v_StaticWeightedSum_va challenge = new v_StaticWeightedSum_va();
        challenge.embedded[0] = new v_LinearAttraction_v(0, 0, behindBall);
        challenge.weights[0] = 1.0;
        challenge.embedded[1] = new v_Swirl_vv(0.3, 0.05, ball, ourGoal);
        challenge.weights[1] = 1.0;
        state = new i_Merge_ba();
        state.embedded[0] = close;
        v_Select_vai select = new v_Select_vai(state);
        select.embedded[0] = hold;
        select.embedded[1] = keeper ? hold : challenge;
        steering = select;
        // kick only when facing their goal's half-plane
        NodeBoolean canKick = new b_CanKick_r(abstract_robot);
        kick = new NodeBoolean() {
            @Override
            public boolean Value(long t) {
                double facing = theirGoal.Value(t).t - abstract_robot.getSteerHeading(t);
                return Math.cos(facing) > 0.5 && canKick.Value(t);
            }
        };
    }

    @Override
    public int takeStep() {
        long t = abstract_robot.getTime();
        Vec2 r = steering.Value(t);
        if (r.r > 1) {
            r.setr(1.0);
        }
        abstract_robot.setSteerHeading(t, r.t);
        abstract_robot.setSpeed(t, r.r);
        if (kick.Value(t)) {
            abstract_robot.kick(t);
        }
        abstract_robot.setDisplayString(state.Value(t) == 1 ? "challenge" : "pack");
        return CSSTAT_OK;
    }
}
