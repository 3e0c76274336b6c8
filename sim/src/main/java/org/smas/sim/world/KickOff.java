package org.smas.sim.world;

import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;

/**
 * Kick-off formation (DESIGN.md §3.2): positions of the east team by player
 * number; the west team stands at the same places turned through the centre (x → −x and y → −y, decided: the
 * design negates x only, which put each west player on the other wing of its team frame than its east
 * counterpart). The receiving team pulls players 1 and 3 back. Robots face the other goal, the ball lies still
 * at the centre.
 */
final class KickOff {
    /** East kick-off positions by player number 0..4 (x, y). */
    private static final double[][] KICKING = {{1.2, 0}, {0.5, 0}, {0.15, 0.5}, {0.15, 0}, {0.15, -0.5}};
    /** East positions of the receiving team: players 1 and 3 stand back at (0.5, ±0.25). */
    private static final double[][] RECEIVING = {{1.2, 0}, {0.5, 0.25}, {0.15, 0.5}, {0.5, -0.25}, {0.15, -0.5}};

    private KickOff() {
    }

    /** Places every robot and the ball for a kick-off by {@code kicking}. */
    public static void place(World world, Side kicking) {
        for (int i = 0; i < World.ROBOTS; i++) {
            int id = World.idOf(i);
            Side side = ObjectIds.sideOf(id);
            double[] p = (side == kicking ? KICKING : RECEIVING)[ObjectIds.playerNumber(id)];
            double sign = side == Side.EAST ? 1 : -1;
            world.placeRobot(i, sign * p[0], sign * p[1], side == Side.WEST ? 0 : Math.PI);
        }
        world.placeBall(0, 0);
    }
}
