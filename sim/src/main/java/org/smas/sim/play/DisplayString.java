package org.smas.sim.play;

/**
 * A robot's display string (TeamBots' {@code setDisplayString}): a short label a team shows under its robot, e.g.
 * its role. It changes nothing in play; views draw it and the match record keeps its changes. Cleaned by these rules
 * where it comes in, once: by the team's host (TeamBots' {@code TeamBotsHost}, in the simulator or an RCS) and, for a
 * label another JVM sends in an action, again by the simulator's action intake, which trusts no sender. So the panel,
 * the record and the replay show the same text: printable ASCII (anything else becomes {@code ?}), at most
 * {@link #MAX_LENGTH} characters; the empty string is no label.
 */
public final class DisplayString {
    /** Longest label kept: a role name or a short state, not a log line. */
    public static final int MAX_LENGTH = 40;
    /** No label. */
    public static final String NONE = "";

    private DisplayString() {
    }

    /** The label as views and the record show it; {@code null} is {@link #NONE}. */
    public static String clean(String raw) {
        if (raw == null || raw.isEmpty()) {
            return NONE;
        }
        int n = Math.min(raw.length(), MAX_LENGTH);
        StringBuilder sb = null;
        for (int i = 0; i < n; i++) {
            char c = raw.charAt(i);
            boolean ok = c >= ' ' && c <= '~';
            if (!ok && sb == null) {
                sb = new StringBuilder(n).append(raw, 0, i);
            }
            if (sb != null) {
                sb.append(ok ? c : '?');
            }
        }
        return sb != null ? sb.toString() : n < raw.length() ? raw.substring(0, n) : raw;
    }
}
