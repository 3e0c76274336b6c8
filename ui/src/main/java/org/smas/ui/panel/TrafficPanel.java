package org.smas.ui.panel;

import java.awt.GridLayout;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import org.smas.coach.CoachStats;
import org.smas.report.Latency;
import org.smas.sim.MatchEngine;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.net.ActionIntake;
import org.smas.transport.TransportStats;

/**
 * Counters of lost, refused, superseded and malformed traffic, and the response time so far. Swing thread only.
 */
final class TrafficPanel extends JPanel {
    static final String FRAMES = "Vision frames sent";
    static final String LATE = "Answers late or missing";
    static final String REFUSED = "Actions refused";
    static final String SUPERSEDED = "Actions superseded";
    static final String MALFORMED = "Malformed datagrams";
    static final String RESPONSE = "Response p50 / p99";
    static final String COACH_FRAMES = "Coach: frames skipped";
    static final String COACH_DROPPED = "Coach: instructions dropped";
    static final String COACH_DECLINED = "Coach: permits declined";
    static final String COACH_DECISIONS = "Coach: swaps / passes planned";

    private final Map<String, JLabel> values = new LinkedHashMap<>();

    TrafficPanel() {
        super(new GridLayout(0, 2, 8, 2));
        setBorder(BorderFactory.createTitledBorder("Traffic"));
        for (String k : new String[] {FRAMES, LATE, REFUSED, SUPERSEDED, MALFORMED, RESPONSE, COACH_FRAMES, COACH_DROPPED,
                COACH_DECLINED, COACH_DECISIONS}) {
            JLabel name = new JLabel(k);
            JLabel value = new JLabel("—");
            value.setName(k);
            if (k.equals(SUPERSEDED)) {
                name.setForeground(DropColumns.MUTED);
                value.setForeground(DropColumns.MUTED);
            }
            add(name);
            add(value);
            values.put(k, value);
        }
    }

    void update(MatchEngine engine, WorldSnapshot s, TransportStats actions, CoachStats coach) {
        ActionIntake intake = engine.intake();
        set(FRAMES, Long.toString(s.traffic().framesSent()));
        set(LATE, Long.toString(s.traffic().lateOrMissing()));
        DropCounts drops = DropCounts.ofAll(intake);
        set(REFUSED, Long.toString(drops.refused()));
        values.get(REFUSED).setToolTipText(drops.refusedDetail());
        set(SUPERSEDED, Long.toString(drops.superseded()));
        values.get(SUPERSEDED).setToolTipText(drops.supersededDetail());
        set(MALFORMED, actions == null ? "n/a" : Long.toString(actions.inboundDropped()));
        if (actions != null) {
            values.get(MALFORMED).setToolTipText("malformed " + actions.malformed() + ", oversized " + actions.oversized()
                    + ", non-ASCII " + actions.nonAscii() + ", unknown channel " + actions.unknownChannel());
        }
        Latency rt = engine.latency().responseMs();
        set(RESPONSE, String.format(Locale.ROOT, "%.1f / %.1f ms", rt.p50(), rt.p99()));
        set(COACH_FRAMES, coach == null ? "—" : Long.toString(coach.framesDropped()));
        set(COACH_DROPPED, coach == null ? "—" : Long.toString(coach.instructionsDropped()));
        set(COACH_DECLINED, coach == null ? "—" : Long.toString(coach.permitsDeclined()));
        set(COACH_DECISIONS, coach == null ? "—" : coach.goalieSwaps() + " / " + coach.passesPlanned());
    }

    private void set(String key, String text) {
        JLabel l = values.get(key);
        if (!text.equals(l.getText())) {
            l.setText(text);
        }
    }

    /** A counter's shown text (for tests). */
    String value(String key) {
        return values.get(key).getText();
    }
}
