package org.smas.rcs.behaviour;

/**
 * What a robot does for one frame: steer to {@code heading} (radians, field coordinates, [0, 2π)) at
 * {@code speed} (fraction of top speed, 0..1) and kick when {@code kick} is set.
 */
public record Command(double heading, double speed, boolean kick) {

    public Command {
        if (!Double.isFinite(heading)) {
            throw new IllegalArgumentException("heading must be finite: " + heading);
        }
        if (!(speed >= 0 && speed <= 1)) {
            throw new IllegalArgumentException("speed must be within 0..1: " + speed);
        }
    }

    /** Stand still, facing {@code heading}. */
    public static Command stop(double heading) {
        return new Command(heading, 0, false);
    }
}
