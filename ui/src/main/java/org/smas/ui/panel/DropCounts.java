package org.smas.ui.panel;

import java.util.EnumMap;
import java.util.Map;
import java.util.function.ToLongFunction;
import org.smas.sim.net.ActionIntake;
import org.smas.sim.net.DropReason;

/**
 * Dropped robot actions by cause, split the way a user reads them: refused actions (bad codes, values or
 * senders: worth a look) apart from harmless ones that only lost to a newer answer of the same robot
 * ({@link DropReason#harmless()}).
 */
record DropCounts(Map<DropReason, Long> byCause) {
    static final String HARMLESS_NOTE = "Harmless: answers replaced by a newer answer of the same robot before a "
            + "tick applied them (every answer before kick-off) or overtaken on the way; the robot acts on its newest.";

    DropCounts {
        byCause = Map.copyOf(byCause);
    }

    /** No drops yet. */
    static DropCounts none() {
        return of(r -> 0);
    }

    /** One robot's drops. */
    static DropCounts ofRobot(ActionIntake intake, int robotId) {
        return of(r -> intake.droppedFor(robotId, r));
    }

    /** Every drop of the action port (also those naming no robot). */
    static DropCounts ofAll(ActionIntake intake) {
        return of(intake::dropped);
    }

    private static DropCounts of(ToLongFunction<DropReason> count) {
        Map<DropReason, Long> m = new EnumMap<>(DropReason.class);
        for (DropReason r : DropReason.values()) {
            m.put(r, count.applyAsLong(r));
        }
        return new DropCounts(m);
    }

    /** Actions refused: what a user should look at. */
    long refused() {
        return sum(false);
    }

    /** Actions that lost to a newer answer: harmless. */
    long superseded() {
        return sum(true);
    }

    private long sum(boolean harmless) {
        long n = 0;
        for (Map.Entry<DropReason, Long> e : byCause.entrySet()) {
            if (e.getKey().harmless() == harmless) {
                n += e.getValue();
            }
        }
        return n;
    }

    /** The refused actions by cause, one per line (HTML, for a tooltip). */
    String refusedDetail() {
        String causes = lines(false);
        return "<html>" + (causes.isEmpty() ? "no action refused" : "Refused actions by cause:" + causes) + "</html>";
    }

    /** What the harmless drops are, and their count by cause (HTML, for a tooltip). */
    String supersededDetail() {
        return "<html>" + HARMLESS_NOTE + lines(true) + "</html>";
    }

    private String lines(boolean harmless) {
        StringBuilder b = new StringBuilder();
        for (DropReason r : DropReason.values()) {
            long n = byCause.get(r);
            if (r.harmless() == harmless && (n > 0 || harmless)) {
                b.append("<br>").append(r.label()).append(": ").append(n);
            }
        }
        return b.toString();
    }
}
