package org.smas.rcs.behaviour;

import java.util.ArrayList;
import java.util.List;

import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;

/** Builds constructed vision frames: unplaced robots stand far out of the way along the side walls. */
final class Scene {
    private final List<SeenObject> objects = new ArrayList<>();
    private double ballX;
    private double ballY;
    private long tick;

    static Scene of() {
        return new Scene();
    }

    Scene ball(double x, double y) {
        ballX = x;
        ballY = y;
        return this;
    }

    Scene robot(int id, double x, double y, double heading) {
        objects.removeIf(o -> o.id() == id);
        objects.add(new SeenObject(id, ObjectIds.flagOf(id), x, y, heading));
        return this;
    }

    Scene tick(long t) {
        tick = t;
        return this;
    }

    /** The same situation seen with the teams swapped: every object mirrored through the centre, ids west ↔ east. */
    VisionFrame mirroredFrame() {
        VisionFrame f = frame();
        List<SeenObject> all = new ArrayList<>();
        for (SeenObject o : f.objects()) {
            int id = o.id() == ObjectIds.BALL ? o.id() : o.id() <= ObjectIds.WEST_LAST ? o.id() + 5 : o.id() - 5;
            all.add(new SeenObject(id, ObjectIds.flagOf(id), -o.x(), -o.y(), o.heading() + Math.PI));
        }
        return new VisionFrame(f.tag(), 0, 0, all, f.tick(), -1, GameState.RUNNING, false);
    }

    /** Robots not placed yet park in a row along the south wall, out of play. */
    VisionFrame frame() {
        List<SeenObject> all = new ArrayList<>();
        all.add(new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, ballX, ballY, 0));
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.EAST_LAST; id++) {
            int robot = id;
            SeenObject placed = objects.stream().filter(o -> o.id() == robot).findFirst().orElse(null);
            all.add(placed != null ? placed
                    : new SeenObject(id, ObjectIds.flagOf(id), -1.2 + 0.25 * (id - ObjectIds.WEST_FIRST), -0.70, 0));
        }
        return new VisionFrame(tick, 0, 0, all, tick, -1, GameState.RUNNING, false);
    }
}
