package org.smas.protocol;

import java.util.List;

/**
 * Vision system → everyone, every tick:
 * {@code CH 1;TAG t;SCR w e;[GM s;][TK tick sentMicros clock;]{ID id flag x y h;}}.
 *
 * @param tick       simulator tick of this frame, or −1 when the sender did not say (extension piece {@code TK})
 * @param sentMicros sender's wall clock at send time in µs since the epoch, or −1 (extension piece {@code TK})
 * @param state      game state, or {@code null} when the sender did not say (extension piece {@code GM})
 * @param lockstep   true when the simulator runs the lockstep clock (third field of {@code TK}: 1 lockstep,
 *                   0 real time): the coach then answers every frame and robots wait for that answer
 * @param auth       the frame's MAC under the simulator session's key (extension piece {@code FA}, only with a
 *                   team secret), or {@code null}
 */
public record VisionFrame(long tag, int scoreWest, int scoreEast, List<SeenObject> objects,
                          long tick, long sentMicros, GameState state, boolean lockstep, FrameAuth auth)
        implements Message {

    public VisionFrame {
        objects = List.copyOf(objects);
    }

    /** An unauthenticated frame (no {@code FA} piece). */
    public VisionFrame(long tag, int scoreWest, int scoreEast, List<SeenObject> objects,
                       long tick, long sentMicros, GameState state, boolean lockstep) {
        this(tag, scoreWest, scoreEast, objects, tick, sentMicros, state, lockstep, null);
    }

    /** This frame with {@code a} as its {@code FA} piece ({@code null}: without). */
    public VisionFrame withAuth(FrameAuth a) {
        return new VisionFrame(tag, scoreWest, scoreEast, objects, tick, sentMicros, state, lockstep, a);
    }

    /** This frame with game state {@code s}. */
    public VisionFrame withState(GameState s) {
        return new VisionFrame(tag, scoreWest, scoreEast, objects, tick, sentMicros, s, lockstep, auth);
    }

    @Override
    public int channel() {
        return Channel.VISION;
    }

    /** The object with this id, or {@code null}. */
    public SeenObject object(int id) {
        for (SeenObject o : objects) {
            if (o.id() == id) {
                return o;
            }
        }
        return null;
    }
}
