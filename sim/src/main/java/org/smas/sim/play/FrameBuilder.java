package org.smas.sim.play;

import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.sim.world.Referee;
import org.smas.sim.world.World;

/**
 * The camera's view of the world: a {@link VisionFrame} from the west team's point of view (ball 5, west
 * 6–10 with flag 1, east 11–15 with flag 2), headings in [0, 2π). No ball heading is sensed (TeamBots has no
 * ball-velocity sensor): it reads 0.
 */
public final class FrameBuilder {

    private FrameBuilder() {
    }

    /** The frame of a tick, tagged with the tick itself and without send time (the deterministic form). */
    public static VisionFrame build(World world, Referee referee, long tick, GameState state, boolean lockstep) {
        SeenObject[] objects = new SeenObject[World.ROBOTS + 1];
        objects[0] = new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, world.ballX(), world.ballY(), 0);
        for (int i = 0; i < World.ROBOTS; i++) {
            int id = World.idOf(i);
            int flag = id <= ObjectIds.WEST_LAST ? ObjectIds.FLAG_OURS : ObjectIds.FLAG_THEIRS;
            objects[i + 1] = new SeenObject(id, flag, world.robotX(i), world.robotY(i), world.robotHeading(i));
        }
        return new VisionFrame(tick, referee.scoreWest(), referee.scoreEast(), java.util.List.of(objects),
                tick, -1, state, lockstep);
    }

    /** The same frame as sent at {@code sentMicros} under message id {@code tag}, in game state {@code state}. */
    public static VisionFrame forSending(VisionFrame frame, long tag, long sentMicros, GameState state) {
        return new VisionFrame(tag, frame.scoreWest(), frame.scoreEast(), frame.objects(), frame.tick(),
                sentMicros, state, frame.lockstep());
    }
}
