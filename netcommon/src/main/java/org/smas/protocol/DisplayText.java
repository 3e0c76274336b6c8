package org.smas.protocol;

/**
 * The text of an action's {@code DS} piece: a robot's label, printable ASCII, carried exactly. A text field loses
 * surrounding and repeated spaces and cannot hold {@code ;}, so those characters travel as {@code %HH} (two
 * upper-case hex digits): {@code %} and {@code ;} always, a space when it is the first or the last character or
 * follows a space. Any other character is itself, so a label like {@code marks 1} reads as written.
 */
final class DisplayText {

    private DisplayText() {
    }

    /** Appends {@code label} as the piece's field, after one space; nothing for the empty label. */
    static void escape(String label, TextBuffer out) {
        int n = label.length();
        if (n > 0) {
            out.append(' ');
        }
        for (int i = 0; i < n; i++) {
            char c = label.charAt(i);
            if (c < ' ' || c > '~') {
                throw new IllegalArgumentException("display string must be printable ASCII: " + label);
            }
            boolean loneSpace = c == ' ' && i > 0 && i < n - 1 && label.charAt(i - 1) != ' ';
            if (c == '%' || c == ';' || (c == ' ' && !loneSpace)) {
                out.append('%').append(Character.toUpperCase(Character.forDigit(c >> 4, 16)))
                        .append(Character.toUpperCase(Character.forDigit(c & 15, 16)));
            } else {
                out.append(c);
            }
        }
    }

    /** The label written as {@code text} (a field read to the end of its piece). */
    static String unescape(String text, PieceScanner in) throws ProtocolException {
        if (text.indexOf('%') < 0) {
            return text;
        }
        StringBuilder sb = new StringBuilder(text.length());
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c != '%') {
                sb.append(c);
                continue;
            }
            int hi = i + 2 < text.length() ? Character.digit(text.charAt(i + 1), 16) : -1;
            int lo = hi >= 0 ? Character.digit(text.charAt(i + 2), 16) : -1;
            int v = hi * 16 + lo;
            if (lo < 0 || v < ' ' || v > '~') {
                throw in.error("display string: '%' must start a printable character's two hex digits");
            }
            sb.append((char) v);
            i += 2;
        }
        return sb.toString();
    }
}
