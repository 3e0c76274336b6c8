package org.smas.fcl.parse;

import java.util.ArrayList;
import java.util.List;

import org.smas.fcl.FclException;

/**
 * Splits FCL text into tokens. Skips {@code //} line comments and {@code (* *)} and
 * {@code /* * /} block comments.
 */
final class Lexer {
    private final String text;
    private final String file;
    private int at;
    private int line = 1;
    private int lineStart;

    public Lexer(String text, String file) {
        this.text = text;
        this.file = file;
        if (text.startsWith("\uFEFF")) { // a UTF-8 byte-order mark: skipped, columns count from after it
            at = 1;
            lineStart = 1;
        }
    }

    public List<Token> tokens() {
        List<Token> out = new ArrayList<>();
        while (true) {
            skipBlanksAndComments();
            SourcePos pos = pos();
            if (at >= text.length()) {
                out.add(new Token(Token.Kind.END, "", 0, pos));
                return out;
            }
            out.add(next(pos));
        }
    }

    private Token next(SourcePos pos) {
        char c = text.charAt(at);
        if (Character.isLetter(c) || c == '_') {
            int start = at;
            while (at < text.length() && (Character.isLetterOrDigit(text.charAt(at)) || text.charAt(at) == '_')) {
                at++;
            }
            return new Token(Token.Kind.WORD, text.substring(start, at), 0, pos);
        }
        if (Character.isDigit(c) || ((c == '-' || c == '+' || c == '.') && startsNumber(at))) {
            return number(pos);
        }
        switch (c) {
            case ':':
                if (peek(1) == '=') {
                    at += 2;
                    return new Token(Token.Kind.ASSIGN, ":=", 0, pos);
                }
                at++;
                return new Token(Token.Kind.COLON, ":", 0, pos);
            case ';':
                at++;
                return new Token(Token.Kind.SEMICOLON, ";", 0, pos);
            case '(':
                at++;
                return new Token(Token.Kind.LPAREN, "(", 0, pos);
            case ')':
                at++;
                return new Token(Token.Kind.RPAREN, ")", 0, pos);
            case ',':
                at++;
                return new Token(Token.Kind.COMMA, ",", 0, pos);
            case '.':
                if (peek(1) == '.') {
                    at += 2;
                    return new Token(Token.Kind.DOTS, "..", 0, pos);
                }
                break;
            case '*':
            case '/':
            case '^':
            case '%':
            case '+':
            case '-':
                at++;
                return new Token(Token.Kind.OP, String.valueOf(c), 0, pos);
            default:
                break;
        }
        throw new FclException(file, pos.line(), pos.column(), "unexpected character '" + c + "'");
    }

    /** A sign or a dot starts a number only when a digit follows (so ".." stays a range). */
    private boolean startsNumber(int i) {
        char c = text.charAt(i);
        if (c == '-' || c == '+') {
            char d = charAt(i + 1);
            return Character.isDigit(d) || (d == '.' && Character.isDigit(charAt(i + 2)));
        }
        return c == '.' && Character.isDigit(charAt(i + 1)) && (i == 0 || text.charAt(i - 1) != '.');
    }

    private Token number(SourcePos pos) {
        int start = at;
        if (text.charAt(at) == '-' || text.charAt(at) == '+') {
            at++;
        }
        digits();
        if (charAt(at) == '.' && Character.isDigit(charAt(at + 1))) {
            at++;
            digits();
        }
        if ((charAt(at) == 'e' || charAt(at) == 'E')
                && (Character.isDigit(charAt(at + 1))
                || ((charAt(at + 1) == '-' || charAt(at + 1) == '+') && Character.isDigit(charAt(at + 2))))) {
            at += 2;
            digits();
        }
        String s = text.substring(start, at);
        double v = Double.parseDouble(s);
        if (Double.isInfinite(v)) {
            throw new FclException(file, pos.line(), pos.column(), "number out of range: " + s);
        }
        return new Token(Token.Kind.NUMBER, s, v, pos);
    }

    private void digits() {
        while (at < text.length() && Character.isDigit(text.charAt(at))) {
            at++;
        }
    }

    private void skipBlanksAndComments() {
        while (at < text.length()) {
            char c = text.charAt(at);
            if (c == '\n') {
                at++;
                line++;
                lineStart = at;
            } else if (Character.isWhitespace(c)) {
                at++;
            } else if (c == '/' && peek(1) == '/') {
                while (at < text.length() && text.charAt(at) != '\n') {
                    at++;
                }
            } else if (c == '(' && peek(1) == '*') {
                blockComment("*)");
            } else if (c == '/' && peek(1) == '*') {
                blockComment("*/");
            } else {
                return;
            }
        }
    }

    private void blockComment(String close) {
        SourcePos start = pos();
        at += 2;
        while (at < text.length()) {
            if (text.startsWith(close, at)) {
                at += 2;
                return;
            }
            if (text.charAt(at) == '\n') {
                line++;
                lineStart = at + 1;
            }
            at++;
        }
        throw new FclException(file, start.line(), start.column(), "comment is not closed (expected '" + close + "')");
    }

    private char peek(int ahead) {
        return charAt(at + ahead);
    }

    private char charAt(int i) {
        return i < text.length() ? text.charAt(i) : '\0';
    }

    private SourcePos pos() {
        return new SourcePos(line, at - lineStart + 1);
    }
}
