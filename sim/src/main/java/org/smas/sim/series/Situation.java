package org.smas.sim.series;

import java.util.List;
import java.util.Set;
import org.smas.sim.world.World;

/**
 * One arranged situation of a test series: where the ball and the robots stand (robots not listed keep their
 * kick-off places), which robots are frozen where they stand, the seed of its ball noise, and how long a pass
 * may take to be kicked before the situation counts as played without one.
 *
 * @param kickWithinSeconds once this long is played with no pass under way, the situation is over
 */
public record Situation(int number, long seed, double ballX, double ballY, List<Placement> robots,
                        Set<Integer> frozen, double kickWithinSeconds) {

    /** A robot at rest at {@code x, y} facing {@code heading} (radians). */
    public record Placement(int id, double x, double y, double heading) {
    }

    public Situation {
        robots = List.copyOf(robots);
        frozen = Set.copyOf(frozen);
    }

    /** Puts everyone in place, at rest. */
    void arrange(World w) {
        w.placeBall(ballX, ballY);
        for (Placement p : robots) {
            w.placeRobot(World.indexOf(p.id()), p.x(), p.y(), p.heading());
        }
    }
}
