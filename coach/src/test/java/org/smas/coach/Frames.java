package org.smas.coach;

import java.util.ArrayList;
import java.util.List;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;

/** Builds vision frames (west point of view, as on the wire) for tests. */
public final class Frames {
    private final List<SeenObject> objects = new ArrayList<>();
    private GameState state = GameState.RUNNING;
    private boolean lockstep;

    public static Frames frame() {
        return new Frames();
    }

    public Frames ball(double x, double y) {
        objects.add(new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, x, y, 0));
        return this;
    }

    public Frames robot(int id, double x, double y) {
        objects.add(new SeenObject(id, ObjectIds.flagOf(id), x, y, 0));
        return this;
    }

    public Frames state(GameState s) {
        state = s;
        return this;
    }

    public Frames lockstep() {
        lockstep = true;
        return this;
    }

    public VisionFrame tag(long tag) {
        return new VisionFrame(tag, 0, 0, objects, tag, -1, state, lockstep);
    }
}
