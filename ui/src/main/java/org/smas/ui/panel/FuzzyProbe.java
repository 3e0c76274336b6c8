package org.smas.ui.panel;

import java.util.ArrayList;
import java.util.List;
import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;
import org.smas.geom.Angles;
import org.smas.geom.Field;
import org.smas.geom.Vec2;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.rcs.behaviour.WorldView;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;

/**
 * The fuzzy systems' inputs and outputs for one robot, computed by the panel from the frame the simulator
 * broadcasts, with the robots' own world view and the same input definitions as their behaviours (DESIGN.md §5):
 * <ul>
 * <li>avoidance, for the robot heading for the ball: the nearest robot in the way; distance = rim gap in robot
 * radii, angle = |ball bearing − obstacle bearing| in degrees;</li>
 * <li>pass angle, for a pass from the ball to this robot: every opponent nearer the ball than the robot gives
 * distance = r / R and angle = |θ| in degrees; Equation 3 combines their corrections.</li>
 * </ul>
 * A display aid, not the robot's own decision (that runs in its RCS). Thread-confined (owns its evaluators).
 */
final class FuzzyProbe {
    private static final double R = Field.ROBOT_RADIUS;
    private static final double FLEE = 2.1 * R;

    /** The avoidance system's reading; {@code obstacleId} 0 = nothing in the way, no fuzzy step. */
    record Avoidance(int obstacleId, boolean fleeing, double distance, double angle, double turn, double speed) {
        static final Avoidance CLEAR = new Avoidance(0, false, Double.NaN, Double.NaN, Double.NaN, Double.NaN);

        boolean evaluated() {
            return obstacleId != 0 && !fleeing;
        }
    }

    /** One opponent's input to the pass-angle system and its correction (radians). */
    record PassInput(int opponentId, double distance, double angle, double turn, double correction) {
    }

    /** Everything for one robot at one tick. */
    record Reading(int robotId, long tick, Avoidance avoidance, List<PassInput> pass, double passCorrection) {
    }

    private final CompiledBlock avoidanceBlock;
    private final CompiledBlock passBlock;
    private final FuzzyEvaluator avoid;
    private final FuzzyEvaluator pass;

    FuzzyProbe(FuzzyRules rules) {
        this.avoidanceBlock = rules.avoidance();
        this.passBlock = rules.passAngle();
        this.avoid = avoidanceBlock.newEvaluator();
        this.pass = passBlock.newEvaluator();
    }

    CompiledBlock avoidanceBlock() {
        return avoidanceBlock;
    }

    CompiledBlock passBlock() {
        return passBlock;
    }

    /** The reading for {@code robotId}, or {@code null} when that robot is not on the field. */
    Reading read(WorldSnapshot s, int robotId) {
        WorldView view = new WorldView(robotId);
        if (!view.update(frameOf(s))) {
            return null;
        }
        Avoidance a = avoidance(view);
        List<PassInput> inputs = new ArrayList<>();
        double correction = passAngle(view, inputs);
        return new Reading(robotId, s.time().tick(), a, List.copyOf(inputs), correction);
    }

    private Avoidance avoidance(WorldView w) {
        Vec2 target = w.ball();
        double reach = target.r() + R;
        int nearestId = 0;
        Vec2 nearest = null;
        double nearestD = Double.POSITIVE_INFINITY;
        for (int i = 0; i < w.teammateCount(); i++) {
            double d = w.teammate(i).r();
            if (d < nearestD && (d < FLEE || d < reach)) {
                nearestD = d;
                nearest = w.teammate(i);
                nearestId = w.teammateId(i);
            }
        }
        for (int i = 0; i < w.opponentCount(); i++) {
            double d = w.opponent(i).r();
            if (d < nearestD && (d < FLEE || d < reach)) {
                nearestD = d;
                nearest = w.opponent(i);
                nearestId = w.opponentId(i);
            }
        }
        if (nearest == null) {
            return Avoidance.CLEAR;
        }
        if (nearestD < FLEE) {
            return new Avoidance(nearestId, true, Double.NaN, Double.NaN, Double.NaN, 1);
        }
        double distance = Math.max(0, nearestD - 2 * R) / R;
        double angle = Math.abs(Angles.degrees(Angles.normalize(nearest.t() - target.t())));
        avoid.setVariable("distance", distance);
        avoid.setVariable("angle", angle);
        avoid.evaluate();
        return new Avoidance(nearestId, false, distance, angle, avoid.getVariable("turn"), avoid.getVariable("speed"));
    }

    private double passAngle(WorldView w, List<PassInput> out) {
        Vec2 ball = w.ballAbs();
        Vec2 toReceiver = w.me().minus(ball);
        double base = toReceiver.t();
        double maxPositive = 0;
        double minNegative = 0;
        for (int i = 0; i < w.opponentCount(); i++) {
            Vec2 o = w.opponentAbs(i).minus(ball);
            if (o.r() >= toReceiver.r()) {
                continue;
            }
            double theta = Angles.normalize(o.t() - base);
            double distance = o.r() / R;
            double angle = Math.abs(Angles.degrees(theta));
            pass.setVariable("distance", distance);
            pass.setVariable("angle", angle);
            pass.evaluate();
            double turn = pass.getVariable("turn");
            if (!Double.isFinite(turn)) {
                turn = 0;
            }
            double c = -Math.signum(theta) * Angles.radians(turn);
            out.add(new PassInput(w.opponentId(i), distance, angle, turn, c));
            if (c > maxPositive) {
                maxPositive = c;
            } else if (c < minNegative) {
                minNegative = c;
            }
        }
        return maxPositive + minNegative;
    }

    /** The frame the vision system sends for this snapshot (positions and headings; tags do not matter here). */
    static VisionFrame frameOf(WorldSnapshot s) {
        List<SeenObject> objects = new ArrayList<>(11);
        objects.add(new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, s.ball().x(), s.ball().y(), 0));
        for (RobotView r : s.robots()) {
            objects.add(new SeenObject(r.id(), ObjectIds.flagOf(r.id()), r.x(), r.y(), r.heading()));
        }
        return new VisionFrame(s.time().tick(), s.score().west(), s.score().east(), objects, s.time().tick(), -1, s.time().state(), false);
    }
}
