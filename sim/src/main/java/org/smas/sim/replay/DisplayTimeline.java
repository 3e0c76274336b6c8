package org.smas.sim.replay;

import java.util.Arrays;
import org.smas.sim.play.DisplayString;
import org.smas.sim.world.World;

/**
 * The robots' display strings through a recorded match, kept as changes: per robot the ticks from which a label
 * shows and the label. A record's {@code DS t id text} line shows from tick index {@code t + 1} on (the frame after
 * the decision that set it), as the control panel shows it live. Few changes in a match, so little memory.
 */
final class DisplayTimeline {
    private final int[][] from = new int[World.ROBOTS][];
    private final String[][] text = new String[World.ROBOTS][];
    private final int[] count = new int[World.ROBOTS];

    DisplayTimeline() {
        for (int i = 0; i < World.ROBOTS; i++) {
            from[i] = new int[] {0};
            text[i] = new String[] {DisplayString.NONE};
            count[i] = 1;
        }
    }

    /** Robot {@code index} shows {@code label} from tick index {@code tick} on (ticks added in order). */
    void set(int index, int tick, String label) {
        int n = count[index];
        if (from[index][n - 1] == tick) {
            text[index][n - 1] = label;
            return;
        }
        if (n == from[index].length) {
            from[index] = Arrays.copyOf(from[index], n * 2);
            text[index] = Arrays.copyOf(text[index], n * 2);
        }
        from[index][n] = tick;
        text[index][n] = label;
        count[index] = n + 1;
    }

    /** The label robot {@code index} shows at tick index {@code tick}. */
    String at(int index, int tick) {
        int k = Arrays.binarySearch(from[index], 0, count[index], tick);
        return text[index][k >= 0 ? k : -k - 2];
    }
}
