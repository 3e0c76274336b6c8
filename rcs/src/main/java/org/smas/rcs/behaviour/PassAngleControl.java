package org.smas.rcs.behaviour;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;
import org.smas.geom.Angles;
import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Fuzzy pass-angle adjustment (DESIGN.md §5, rule base {@code AngleControl}), shared by passer and receiver so both
 * predict the same path.
 *
 * <p>In polar coordinates centred on the ball with the ball→receiver direction as angle 0, every opponent
 * nearer the ball than the receiver gives a correction −sign(θ)·turn(r / R, |θ| in degrees). Equation 3 combines
 * them: the largest positive correction plus the most negative one (either term 0 when there is none).
 * Thread-confined: owns its evaluator.
 */
final class PassAngleControl {
    /** The passer aims at this fraction of the ball–receiver distance along the corrected bearing. */
    static final double AIM_FRACTION = 0.66;
    /**
     * Longest pass worth kicking: a 0.5 units/s kick slowed by 0.1 units/s² still arrives at about 0.3 units/s
     * from 1.0 away (catchable); longer balls die on the way or are the goalie's.
     */
    static final double MAX_PASS = 1.0;
    private static final double R = Field.ROBOT_RADIUS;

    private final FuzzyEvaluator fis;
    private final int inDistance;
    private final int inAngle;
    private final int outTurn;

    PassAngleControl(CompiledBlock block) {
        fis = block.newEvaluator();
        inDistance = block.inputIndex("distance");
        inAngle = block.inputIndex("angle");
        outTurn = block.outputIndex("turn");
    }

    /** The correction (radians) of the ball→receiver bearing for the opponents of this view. */
    double correction(WorldView w, Vec2 ball, Vec2 receiver) {
        Vec2 toReceiver = receiver.minus(ball);
        double base = toReceiver.t();
        double receiverDistance = toReceiver.r();
        double maxPositive = 0;
        double minNegative = 0;
        for (int i = 0, n = w.opponentCount(); i < n; i++) {
            Vec2 o = w.opponentAbs(i).minus(ball);
            double r = o.r();
            if (r >= receiverDistance) {
                continue;
            }
            double theta = Angles.normalize(o.t() - base);
            double c = -Math.signum(theta) * Angles.radians(turnDegrees(r / R, Math.abs(Angles.degrees(theta))));
            if (c > maxPositive) {
                maxPositive = c;
            } else if (c < minNegative) {
                minNegative = c;
            }
        }
        return maxPositive + minNegative;
    }

    /** Whether a pass from the ball to the receiver is short enough to be made now. */
    static boolean inRange(Vec2 ball, Vec2 receiver) {
        return ball.distance(receiver) <= MAX_PASS;
    }

    /** The corrected bearing of the pass from the ball to the receiver. */
    double passBearing(WorldView w, Vec2 ball, Vec2 receiver) {
        return Angles.normalize(receiver.minus(ball).t() + correction(w, ball, receiver));
    }

    /** The passer's aim point: ball + 0.66·|receiver − ball| along the corrected bearing. */
    Vec2 aimPoint(WorldView w, Vec2 ball, Vec2 receiver) {
        return ball.plus(Vec2.polar(AIM_FRACTION * receiver.distance(ball), passBearing(w, ball, receiver)));
    }

    /** One evaluation of the rule base: turn in degrees for an opponent at {@code distance} radii, {@code angle}°. */
    double turnDegrees(double distance, double angle) {
        fis.setInput(inDistance, distance);
        fis.setInput(inAngle, angle);
        fis.evaluate();
        double t = fis.output(outTurn);
        return Double.isFinite(t) ? t : 0;
    }
}
