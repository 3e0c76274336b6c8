package org.smas.ui.panel;

import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;

/** The match-end summary as the panel shows it, from the simulator's summary tree. */
final class SummaryText {
    private SummaryText() {
    }

    static String of(Map<String, Object> summary, Path log) {
        StringBuilder sb = new StringBuilder();
        Map<?, ?> score = map(summary.get("score"));
        sb.append(String.format(Locale.ROOT, "Score            west %s : %s east  (%s vs %s)%n", score.get("west"),
                score.get("east"), summary.get("west"), summary.get("east")));
        sb.append(String.format(Locale.ROOT, "Played           %s ticks of %s ms%s%n", summary.get("ticks"),
                summary.get("tick_ms"), Boolean.TRUE.equals(summary.get("complete")) ? " (full match)" : " (ended early)"));
        Map<?, ?> passes = map(summary.get("passes"));
        sb.append(String.format(Locale.ROOT, "Passes           %s started, %s completed, %s intercepted, %s out of play, "
                        + "%s expired%n", passes.get("started"), passes.get("completed"), passes.get("intercepted"),
                passes.get("out_of_play"), passes.get("expired")));
        appendLatency(sb, "Response time", map(summary.get("response_ms")));
        appendLatency(sb, "  network", map(summary.get("network_ms")));
        appendLatency(sb, "  decision", map(summary.get("decision_ms")));
        sb.append(String.format(Locale.ROOT, "Frames sent      %s; late or missing answers %s%n", summary.get("frames_sent"),
                summary.get("late_or_missing_actions")));
        sb.append("Match log        ").append(log == null ? "none (start smas sim with --record FILE)"
                : log.toAbsolutePath().toString()).append('\n');
        return sb.toString();
    }

    /** A window showing the summary (not modal: the panel stays usable). */
    static javax.swing.JDialog dialog(java.awt.Frame owner, String text) {
        javax.swing.JTextArea area = new javax.swing.JTextArea(text);
        area.setName("summaryText");
        area.setEditable(false);
        area.setFont(new java.awt.Font(java.awt.Font.MONOSPACED, java.awt.Font.PLAIN, 13));
        area.setBorder(javax.swing.BorderFactory.createEmptyBorder(8, 8, 8, 8));
        javax.swing.JDialog d = new javax.swing.JDialog(owner, "Match summary", false);
        d.setName("summaryDialog");
        d.add(new javax.swing.JScrollPane(area));
        d.pack();
        d.setLocationRelativeTo(owner);
        return d;
    }

    private static void appendLatency(StringBuilder sb, String label, Map<?, ?> m) {
        sb.append(String.format(Locale.ROOT, "%-16s p50 %s ms, p90 %s ms, p99 %s ms, max %s ms (%s actions)%n", label,
                ms(m.get("p50")), ms(m.get("p90")), ms(m.get("p99")), ms(m.get("max")), m.get("count")));
    }

    private static String ms(Object v) {
        return v instanceof Number n ? String.format(Locale.ROOT, "%.2f", n.doubleValue()) : "?";
    }

    private static Map<?, ?> map(Object o) {
        return o instanceof Map<?, ?> m ? m : Map.of();
    }
}
