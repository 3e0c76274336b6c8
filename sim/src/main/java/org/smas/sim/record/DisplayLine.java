package org.smas.sim.record;

/**
 * A match record's display-string line: {@code DS tick robotId text} — robot {@code robotId}'s team set the label
 * {@code text} (to the end of the line; nothing after the id: the label was cleared) while deciding tick
 * {@code tick}. Written after that tick's instruction copies, only when a label changes, so records of matches
 * without labels (no TeamBots team) have none. Not a protocol message: it never travels.
 */
public record DisplayLine(long tick, int robotId, String text) {
    /** How the line starts. */
    public static final String PREFIX = "DS ";

    public DisplayLine {
        text = text == null ? "" : text;
    }

    /** Appends the line (without its newline). */
    public void appendTo(StringBuilder out) {
        out.append(PREFIX).append(tick).append(' ').append(robotId);
        if (!text.isEmpty()) {
            out.append(' ').append(text);
        }
    }

    public static boolean isOne(String line) {
        return line.startsWith(PREFIX);
    }

    /** Reads a line written by {@link #appendTo}. */
    public static DisplayLine parse(String line) {
        if (!isOne(line)) {
            throw new IllegalArgumentException("not a display-string line: " + line);
        }
        String body = line.substring(PREFIX.length());
        int a = body.indexOf(' ');
        int b = a < 0 ? -1 : body.indexOf(' ', a + 1);
        try {
            long tick = Long.parseLong(a < 0 ? body : body.substring(0, a));
            int id = Integer.parseInt(a < 0 ? "" : b < 0 ? body.substring(a + 1) : body.substring(a + 1, b));
            return new DisplayLine(tick, id, b < 0 ? "" : body.substring(b + 1));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("bad display-string line (DS tick robot text): " + line);
        }
    }
}
