package org.smas.coach.roles;

import java.util.Objects;
import org.smas.coach.formation.Formation;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.protocol.Strategy;

/**
 * The standing role of every player of our team (goalie, backup or sweeper, offside, drive ball, center or
 * forward) with its object. Starts from the {@link Formation}'s initial roles (id mod 5); the goalie swap exchanges
 * entries.
 * Temporary pass/catch instructions live in the pass plan, not here, so roles come back after a pass.
 * Confined to the decision thread; {@link #role(int)} is also read for the control panel's snapshot,
 * which tolerates a value one frame old.
 */
public final class RoleBook {

    private final int firstId;
    private final Formation formation;
    /** The formation played now: the configured one, or what an adapting one plays against man-marking. */
    private Formation playing;
    private final int[] role = new int[ObjectIds.TEAM_SIZE];
    private final int[] object = new int[ObjectIds.TEAM_SIZE];

    /** The design's roles. */
    public RoleBook(Side side) {
        this(side, Formation.DESIGN);
    }

    public RoleBook(Side side, Formation formation) {
        this.firstId = ObjectIds.firstId(side);
        this.formation = Objects.requireNonNull(formation, "formation");
        reset();
    }

    /** Every player back to its initial role in the formation (id mod 5). */
    public void reset() {
        playing = formation;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            role[s] = formation.initialRole(firstId + s);
            object[s] = 0;
        }
    }

    /** The formation the coach started from (its {@code --formation}). */
    public Formation formation() {
        return formation;
    }

    /** The formation played now. */
    public Formation playing() {
        return playing;
    }

    /**
     * Plays {@code next} from now on: the players holding the current formation's player-1 and player-4 roles take
     * {@code next}'s (whoever holds them after goalie swaps). Returns a bit per slot whose role changed.
     */
    public int play(Formation next) {
        Objects.requireNonNull(next, "next");
        int changed = 0;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            int r = role[s];
            int now = r == playing.player1() ? next.player1() : r == playing.player4() ? next.player4() : r;
            if (now != r) {
                role[s] = now;
                changed |= 1 << s;
            }
        }
        playing = next;
        return changed;
    }

    private int slot(int robotId) {
        int s = robotId - firstId;
        if (s < 0 || s >= ObjectIds.TEAM_SIZE) {
            throw new IllegalArgumentException("robot " + robotId + " is not on this team");
        }
        return s;
    }

    public int role(int robotId) {
        return role[slot(robotId)];
    }

    public int object(int robotId) {
        return object[slot(robotId)];
    }

    /** The robot whose standing role is goalie, or −1 when nobody has it. */
    public int goalie() {
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (role[s] == Strategy.GOALIE) {
                return firstId + s;
            }
        }
        return -1;
    }

    /** Exchanges the standing roles (and objects) of two players. */
    public void swap(int a, int b) {
        int sa = slot(a), sb = slot(b);
        int r = role[sa], o = object[sa];
        role[sa] = role[sb];
        object[sa] = object[sb];
        role[sb] = r;
        object[sb] = o;
    }
}
