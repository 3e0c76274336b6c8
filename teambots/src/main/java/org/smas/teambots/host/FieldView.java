package org.smas.teambots.host;

import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;

/**
 * The simulator's frame in the form the robots of a side read it: positions by object id, in metres in the
 * global frame TeamBots uses (origin at the centre, +x east), so no unit conversion is needed. Refreshed once
 * per tick and shared by the side's robots.
 */
final class FieldView {
    final double[] x = new double[ObjectIds.EAST_LAST + 1];
    final double[] y = new double[ObjectIds.EAST_LAST + 1];
    final double[] heading = new double[ObjectIds.EAST_LAST + 1];
    long tick = -1;
    int scoreWest;
    int scoreEast;
    /** Scores of the previous tick's frame, for {@code getJustScored}. */
    int lastWest;
    int lastEast;

    /** Reads {@code frame} unless it is the one already read. */
    void update(VisionFrame frame) {
        if (frame.tick() == tick) {
            return;
        }
        lastWest = tick < 0 ? frame.scoreWest() : scoreWest;
        lastEast = tick < 0 ? frame.scoreEast() : scoreEast;
        tick = frame.tick();
        scoreWest = frame.scoreWest();
        scoreEast = frame.scoreEast();
        for (SeenObject o : frame.objects()) {
            if (o.id() >= 0 && o.id() < x.length) {
                x[o.id()] = o.x();
                y[o.id()] = o.y();
                heading[o.id()] = o.heading();
            }
        }
    }

    double ballX() {
        return x[ObjectIds.BALL];
    }

    double ballY() {
        return y[ObjectIds.BALL];
    }
}
