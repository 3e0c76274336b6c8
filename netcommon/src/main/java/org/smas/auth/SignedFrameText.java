package org.smas.auth;

/**
 * Where the signed text of a received frame ends: the simulator signs a frame's bytes before its {@code FA} piece,
 * which is the frame's last piece (docs/SECURITY.md, "Byte-exact MAC inputs"). Reading those bytes as they arrived
 * spares a subscriber encoding the decoded frame again.
 */
final class SignedFrameText {
    private SignedFrameText() {
    }

    /**
     * The number of bytes before the {@code FA} piece of {@code text[0, length)}, or −1 when the last piece is not
     * an {@code FA} piece (white space and the final {@code ;} after it are allowed; pieces never hold a {@code ;}).
     */
    static int signedLength(byte[] text, int length) {
        int end = length;
        while (end > 0 && isSpace(text[end - 1])) {
            end--;
        }
        if (end > 0 && text[end - 1] == ';') {
            end--;
        }
        int start = end;
        while (start > 0 && text[start - 1] != ';') {
            start--;
        }
        if (start == 0) {
            return -1; // one piece only: no frame
        }
        while (start < end && isSpace(text[start])) {
            start++;
        }
        boolean fa = end - start > 3 && text[start] == 'F' && text[start + 1] == 'A' && isSpace(text[start + 2]);
        return fa ? start : -1;
    }

    private static boolean isSpace(byte b) {
        return b == ' ' || b == '\t' || b == '\r' || b == '\n';
    }
}
