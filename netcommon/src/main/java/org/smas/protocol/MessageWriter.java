package org.smas.protocol;

/**
 * Writes the canonical text of every message: single spaces between fields, every piece ending with
 * {@code ;}, pieces in the order of docs/PROTOCOL.md, numbers as the shortest text that reads back to the
 * same value. Refuses (IllegalArgumentException) a message its own decoder would refuse, so a bug shows at
 * the sender, not as a silent drop at the receiver. Stateless.
 */
final class MessageWriter {
    private MessageWriter() {
    }

    private static final ThreadLocal<TextBuffer> BUFFER = ThreadLocal.withInitial(TextBuffer::new);

    /** The canonical text of {@code m} in this thread's buffer, valid until the thread's next call. */
    static TextBuffer write(Message m) {
        TextBuffer buf = BUFFER.get();
        buf.clear();
        write(m, buf);
        return buf;
    }

    private static void write(Message m, TextBuffer out) {
        if (!Channel.isKnown(m.channel())) {
            throw new IllegalArgumentException("unknown channel " + m.channel());
        }
        if (m.tag() < 0) {
            throw new IllegalArgumentException("negative tag " + m.tag());
        }
        out.append("CH ").append(m.channel()).append(";TAG ").append(m.tag()).append(';');
        if (m instanceof VisionFrame f) {
            frame(f, out);
        } else if (m instanceof CoachInstruction c) {
            instruction(c, out);
        } else if (m instanceof InstructionCopy c) {
            check(c.frameTag() >= 0, "copy frame tag", c.frameTag());
            out.append("IC ").append(c.frameTag()).append(';');
            body(c.instruction(), out);
            auth(c.auth(), out);
        } else if (m instanceof RobotAction a) {
            action(a, out);
        } else if (m instanceof CodedAction a) {
            robot(a.robotId());
            check(ActionOp.isShortCode(a.code()), "action code", a.code());
            out.append("ID ").append(a.robotId()).append(' ').append(a.code()).append(';');
            auth(a.auth(), out);
        } else if (m instanceof PermitRequest r) {
            request(r, out);
        } else if (m instanceof PermitGrant g) {
            grant(g, out);
        } else if (m instanceof PermitDecline d) {
            decline(d, out);
        } else if (m instanceof VisionSubscription s) {
            subscription(s, out);
        } else if (m instanceof Heartbeat) {
            out.append("HB;");
        } else if (m instanceof GameStateChange g) {
            out.append("GM ").append(g.state().code()).append(';');
        }
    }

    private static void frame(VisionFrame f, TextBuffer out) {
        check(f.scoreWest() >= 0 && f.scoreEast() >= 0, "score", Math.min(f.scoreWest(), f.scoreEast()));
        out.append("SCR ").append(f.scoreWest()).append(' ').append(f.scoreEast()).append(';');
        if (f.state() != null) {
            out.append("GM ").append(f.state().code()).append(';');
        }
        if (f.tick() >= 0 || f.sentMicros() >= 0 || f.lockstep()) {
            check(f.tick() >= -1 && f.sentMicros() >= -1, "TK field", Math.min(f.tick(), f.sentMicros()));
            out.append("TK ").append(f.tick()).append(' ').append(f.sentMicros()).append(' ')
                    .append(f.lockstep() ? 1 : 0).append(';');
        }
        for (SeenObject o : f.objects()) {
            check(ObjectIds.isValid(o.id()), "object id", o.id());
            check(o.flag() == ObjectIds.flagOf(o.id()), "flag", o.flag());
            out.append("ID ").append(o.id()).append(' ').append(o.flag()).append(' ');
            number(o.x(), out);
            out.append(' ');
            number(o.y(), out);
            out.append(' ');
            number(o.heading(), out);
            out.append(';');
        }
        FrameAuth a = f.auth();
        if (a != null) {
            out.append("FA ").append(a.session()).append(' ').append(a.nonce()).append(' ').append(a.mac())
                    .append(';');
        }
    }

    private static void instruction(CoachInstruction c, TextBuffer out) {
        if (c.frameTag() >= 0) {
            out.append("FR ").append(c.frameTag()).append(';');
        }
        body(c, out);
    }

    /** The pieces after {@code FR}: {@code GS}, {@code ID}, {@code SP}. */
    private static void body(CoachInstruction c, TextBuffer out) {
        if (c.team() != null) {
            code(c.team().strategy(), "team strategy");
            code(c.team().object(), "object");
            out.append("GS ").append(c.team().strategy()).append(' ').append(c.team().object()).append(';');
        }
        for (PlayerInstruction p : c.players()) {
            robot(p.robotId());
            code(p.strategy(), "strategy");
            code(p.object(), "object");
            out.append("ID ").append(p.robotId()).append(' ').append(p.strategy()).append(' ').append(p.object())
                    .append(';');
        }
        for (SupportSpot s : c.spots()) {
            robot(s.robotId());
            out.append("SP ").append(s.robotId()).append(' ');
            number(s.x(), out);
            out.append(' ');
            number(s.y(), out);
            out.append(';');
        }
    }

    private static void action(RobotAction a, TextBuffer out) {
        robot(a.robotId());
        check(ActionOp.isLongOp(a.op()), "op", a.op());
        out.append("ID ").append(a.robotId()).append(' ');
        number(a.steer(), out);
        out.append(' ');
        number(a.speed(), out);
        out.append(' ').append(a.op()).append(';');
        if (a.decisionMicros() >= 0) {
            out.append("DT ").append(a.decisionMicros()).append(';');
        }
        if (a.passTo() != 0) {
            robot(a.passTo());
            out.append("PS ").append(a.passTo()).append(';');
        }
        if (a.displayString() != null) {
            out.append("DS");
            DisplayText.escape(a.displayString(), out);
            out.append(';');
        }
        auth(a.auth(), out);
    }

    private static void auth(ActionAuth a, TextBuffer out) {
        if (a != null) {
            out.append("AU ").append(a.epoch()).append(' ').append(a.counter()).append(' ').append(a.mac())
                    .append(';');
        }
    }

    private static void request(PermitRequest r, TextBuffer out) {
        check(r.wantedId() == 0 || ObjectIds.isRobot(r.wantedId()), "wanted id", r.wantedId());
        out.append("PQ ").append(r.wantedId()).append(';');
        if (r.name() != null) {
            out.append("NM ").append(token(r.name(), "name")).append(';');
        }
        if (r.secret() != null) {
            out.append("SEC ").append(token(r.secret(), "secret")).append(';');
        }
        if (r.nonce() != null) {
            check(ActionAuth.isHex(r.nonce(), 16, 64), "nonce length", r.nonce().length());
            out.append("AN ").append(r.nonce()).append(';');
        }
        if (r.proof() != null) {
            check(ActionAuth.isHex(r.proof(), 16, 64), "proof length", r.proof().length());
            out.append("AP ").append(r.proof()).append(';');
        }
    }

    private static void grant(PermitGrant g, TextBuffer out) {
        robot(g.robotId());
        if (g.side() == null || g.mode() == null || g.vision() == null || g.sim() == null) {
            throw new IllegalArgumentException("permit grant needs side, mode, vision and sim endpoints: " + g);
        }
        check(ObjectIds.sideOf(g.robotId()) == g.side(), "robot id for side " + g.side(), g.robotId());
        out.append("PG ").append(g.robotId()).append(' ').append(g.side().code()).append(' ')
                .append(g.mode().code()).append(';');
        endpoint("VS ", g.vision(), out);
        endpoint("SIM ", g.sim(), out);
        if (g.auth() != null) {
            out.append("AK ").append(g.auth().epoch()).append(' ').append(g.auth().proof()).append(';');
        }
    }

    private static void endpoint(String prefix, Endpoint e, TextBuffer out) {
        check(e.port() > 0, "port", e.port());
        out.append(prefix).append(token(e.host(), "host")).append(' ').append(e.port()).append(';');
    }

    private static void decline(PermitDecline d, TextBuffer out) {
        check(d.reason() >= 1 && d.reason() <= 255, "decline reason", d.reason());
        out.append("PD ").append(d.reason());
        String text = d.text() == null ? "" : d.text().strip();
        if (!text.isEmpty()) {
            for (int i = 0; i < text.length(); i++) {
                char ch = text.charAt(i);
                if (ch == ';' || ch > '~' || (ch < ' ' && ch != '\t')) {
                    throw new IllegalArgumentException("decline text must be printable ASCII without ';': " + text);
                }
            }
            out.append(' ').append(text);
        }
        out.append(';');
        if (d.challenge() != null) {
            check(ActionAuth.isHex(d.challenge(), 16, 64), "challenge length", d.challenge().length());
            out.append("AC ").append(d.challenge()).append(';');
        }
    }

    private static void subscription(VisionSubscription s, TextBuffer out) {
        check(s.port() >= 1 && s.port() <= 65535, "port", s.port());
        check(s.robotId() == 0 || ObjectIds.isRobot(s.robotId()), "robot id", s.robotId());
        out.append(s.subscribe() ? "SUB " : "UNSUB ").append(s.port());
        if (s.robotId() != 0) {
            out.append(' ').append(s.robotId());
        }
        out.append(';');
        auth(s.auth(), out);
    }

    private static void number(double v, TextBuffer out) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException("not a finite number: " + v);
        }
        ShortestDouble.append(v, out);
    }

    private static void robot(int id) {
        check(ObjectIds.isRobot(id), "robot id", id);
    }

    private static void code(int c, String what) {
        check(c >= 0 && c <= 255, what, c);
    }

    private static String token(String s, String what) {
        if (s.isEmpty()) {
            throw new IllegalArgumentException(what + " is empty");
        }
        for (int i = 0; i < s.length(); i++) {
            char ch = s.charAt(i);
            if (ch <= ' ' || ch > '~' || ch == ';') {
                throw new IllegalArgumentException(what + " must be printable ASCII without ';' or white space: '"
                        + s + "'");
            }
        }
        return s;
    }

    private static void check(boolean ok, String what, long value) {
        if (!ok) {
            throw new IllegalArgumentException(what + " out of range: " + value);
        }
    }
}
