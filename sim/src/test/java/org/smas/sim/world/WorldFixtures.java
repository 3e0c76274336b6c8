package org.smas.sim.world;

/** Worlds for physics tests: robots parked out of play along the south wall unless a test moves them. */
final class WorldFixtures {
    static final double DT = 0.025;

    private WorldFixtures() {
    }

    static World parked(long seed) {
        World w = new World(seed);
        for (int i = 0; i < World.ROBOTS; i++) {
            w.placeRobot(i, -1.2 + i * 0.25, -0.69, Math.PI / 2);
        }
        w.placeBall(0, 0.3);
        return w;
    }

    static double speed(World w) {
        return Math.hypot(w.ballVx(), w.ballVy());
    }
}
