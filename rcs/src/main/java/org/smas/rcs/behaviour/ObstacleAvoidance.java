package org.smas.rcs.behaviour;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;
import org.smas.geom.Angles;
import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Fuzzy obstacle avoidance (DESIGN.md §5, rule base {@code avoidCollision}): head for the target; when the nearest
 * robot in the way touches me (centres closer than 2.1 R) flee straight away from it at top speed; otherwise
 * ask the fuzzy system how much to turn away and how fast to go.
 *
 * <p>Inputs: {@code distance} = the gap between the two rims in robot radii (so every distance term of the rule
 * base can fire), {@code angle} = |target bearing − obstacle bearing| in degrees (0..180). The heading turns
 * away from the obstacle's side: heading = target bearing − sign(obstacle bearing relative to it) · turn.
 *
 * <p>Only robots that lie nearer than the target (plus a radius) count: what is beyond the target is not in the
 * way. Thread-confined: owns its evaluator.
 */
final class ObstacleAvoidance {
    static final double R = Field.ROBOT_RADIUS;
    /** Centre distance below which two robots touch and I flee. */
    static final double FLEE_DISTANCE = 2.1 * R;
    /** Closer than this to the target I stand still rather than spin on the spot. */
    static final double PARKED = 0.01;

    private final FuzzyEvaluator fis;
    private final int inDistance;
    private final int inAngle;
    private final int outTurn;
    private final int outSpeed;

    ObstacleAvoidance(CompiledBlock block) {
        fis = block.newEvaluator();
        inDistance = block.inputIndex("distance");
        inAngle = block.inputIndex("angle");
        outTurn = block.outputIndex("turn");
        outSpeed = block.outputIndex("speed");
    }

    /**
     * Moves towards {@code target} (a vector from me) at up to {@code speed}, avoiding robots.
     */
    void goTo(WorldView w, Vec2 target, double speed, Move out) {
        double targetBearing = target.t();
        double reach = target.r() + R;
        Vec2 nearest = null;
        double nearestD = Double.POSITIVE_INFINITY;
        for (int i = 0, n = w.teammateCount(); i < n; i++) {
            Vec2 v = w.teammate(i);
            double d = v.r();
            if (d < nearestD && (d < FLEE_DISTANCE || d < reach)) {
                nearestD = d;
                nearest = v;
            }
        }
        for (int i = 0, n = w.opponentCount(); i < n; i++) {
            Vec2 v = w.opponent(i);
            double d = v.r();
            if (d < nearestD && (d < FLEE_DISTANCE || d < reach)) {
                nearestD = d;
                nearest = v;
            }
        }
        if (nearest != null && nearestD < FLEE_DISTANCE) {
            out.set(Angles.normalize(nearest.t() + Math.PI), 1, false);
            return;
        }
        if (target.r() < PARKED) {
            out.hold(w);
            return;
        }
        if (nearest == null) {
            out.set(targetBearing, speed, false);
            return;
        }
        double obstacleBearing = nearest.t();
        double relative = Angles.normalize(obstacleBearing - targetBearing);
        fis.setInput(inDistance, Math.max(0, nearestD - 2 * R) / R);
        fis.setInput(inAngle, Math.abs(Angles.degrees(relative)));
        fis.evaluate();
        double turn = Angles.radians(fis.output(outTurn));
        double fuzzySpeed = fis.output(outSpeed);
        double heading = targetBearing - Math.signum(relative) * turn;
        out.set(Angles.normalize(heading), Math.min(speed, Double.isFinite(fuzzySpeed) ? fuzzySpeed : 1), false);
    }
}
