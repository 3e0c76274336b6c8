package org.smas.protocol;

/** The prefix words of pieces this codec knows (docs/PROTOCOL.md lists what each carries). */
enum Piece {
    CH, TAG, SCR, GM, TK, ID, GS, FR, DT, PS, PQ, NM, SEC, PG, VS, SIM, PD, SUB, UNSUB, SP, HB, AU, AN, AP, AC, AK, IC, FA, DS;

    private final String word = name();

    String word() {
        return word;
    }

    /** The piece whose prefix is {@code text[start, end)}, or {@code null} for a word this codec does not know. */
    static Piece lookup(char[] text, int start, int end) {
        int len = end - start;
        char c0 = text[start];
        Piece candidate;
        switch (len) {
            case 2 -> {
                char c1 = text[start + 1];
                candidate = switch (c0) {
                    case 'C' -> c1 == 'H' ? CH : null;
                    case 'G' -> c1 == 'M' ? GM : c1 == 'S' ? GS : null;
                    case 'T' -> c1 == 'K' ? TK : null;
                    case 'I' -> c1 == 'D' ? ID : c1 == 'C' ? IC : null;
                    case 'F' -> c1 == 'R' ? FR : c1 == 'A' ? FA : null;
                    case 'D' -> c1 == 'T' ? DT : c1 == 'S' ? DS : null;
                    case 'P' -> c1 == 'Q' ? PQ : c1 == 'G' ? PG : c1 == 'D' ? PD : c1 == 'S' ? PS : null;
                    case 'S' -> c1 == 'P' ? SP : null;
                    case 'N' -> c1 == 'M' ? NM : null;
                    case 'V' -> c1 == 'S' ? VS : null;
                    case 'H' -> c1 == 'B' ? HB : null;
                    case 'A' -> c1 == 'U' ? AU : c1 == 'N' ? AN : c1 == 'P' ? AP : c1 == 'C' ? AC
                            : c1 == 'K' ? AK : null;
                    default -> null;
                };
                return candidate;
            }
            case 3 -> candidate = switch (c0) {
                case 'T' -> TAG;
                case 'S' -> text[start + 1] == 'C' ? SCR : text[start + 1] == 'E' ? SEC
                        : text[start + 1] == 'I' ? SIM : SUB;
                default -> null;
            };
            case 5 -> candidate = c0 == 'U' ? UNSUB : null;
            default -> candidate = null;
        }
        if (candidate == null) {
            return null;
        }
        String w = candidate.word;
        for (int i = 1; i < len; i++) {
            if (text[start + i] != w.charAt(i)) {
                return null;
            }
        }
        return candidate;
    }
}
