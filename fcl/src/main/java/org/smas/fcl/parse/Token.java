package org.smas.fcl.parse;

/** One lexical token; {@code text} keeps the spelling of the file. */
record Token(Kind kind, String text, double number, SourcePos pos) {

    public enum Kind { WORD, NUMBER, ASSIGN, COLON, SEMICOLON, LPAREN, RPAREN, COMMA, DOTS, OP, END }

    /** Case-insensitive keyword test (FCL keywords are not case sensitive). */
    public boolean is(String keyword) {
        return kind == Kind.WORD && text.equalsIgnoreCase(keyword);
    }

    /** An arithmetic operator of a FUNCTION term ({@code + - * / ^ %}). */
    public boolean isOp(char op) {
        return kind == Kind.OP && text.charAt(0) == op;
    }

    /** How the token is named in an error message. */
    public String describe() {
        return switch (kind) {
            case END -> "end of file";
            case WORD -> "'" + text + "'";
            case NUMBER -> "number " + text;
            default -> "'" + text + "'";
        };
    }
}
