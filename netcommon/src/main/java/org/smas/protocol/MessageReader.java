package org.smas.protocol;

import java.util.ArrayList;
import java.util.List;
import org.smas.protocol.ProtocolException.Kind;

/**
 * The grammar of every message (docs/PROTOCOL.md): reads {@code CH} and {@code TAG}, then lets the channel
 * and the first known content piece decide the message type. Pieces a message type does not use are
 * skipped and counted (a newer peer may add pieces). One instance per decode.
 */
final class MessageReader {
    private static final int MAX_CODE = 255;
    private static final int MAX_SCORE = 9999;

    private final PieceScanner in;
    private int skipped;

    MessageReader(char[] text, int length) {
        this.in = new PieceScanner(text, length);
    }

    /** Pieces skipped while reading. */
    int skipped() {
        return skipped;
    }

    Message read() throws ProtocolException {
        if (!in.nextPiece()) {
            throw in.error("empty message");
        }
        expect(Piece.CH);
        long ch = in.readLong("channel", 0, Integer.MAX_VALUE);
        if (!Channel.isKnown((int) ch)) {
            throw in.error(Kind.UNKNOWN_CHANNEL, "unknown channel " + ch + " (known: 1 vision, 2 coach, 7 RCS)");
        }
        int channel = (int) ch;
        in.endPiece();
        if (!in.nextPiece()) {
            throw in.error("missing TAG piece");
        }
        expect(Piece.TAG);
        long tag = in.readLong("tag", 0, Long.MAX_VALUE);
        in.endPiece();
        while (in.nextPiece()) {
            Piece p = in.prefix();
            if (p == null) {
                skip();
                continue;
            }
            return switch (p) {
                case HB -> heartbeat(channel, tag);
                case SUB, UNSUB -> subscription(channel, tag, p == Piece.SUB);
                default -> content(channel, tag, p);
            };
        }
        if (channel == Channel.COACH) {
            return new CoachInstruction(tag, -1, null, List.of());
        }
        throw in.error("message has no content piece");
    }

    private Message content(int channel, long tag, Piece first) throws ProtocolException {
        switch (channel) {
            case Channel.VISION:
                if (first == Piece.SCR) {
                    return visionFrame(tag);
                }
                if (first == Piece.GM) {
                    return gameState(tag);
                }
                break;
            case Channel.COACH:
                if (first == Piece.FR || first == Piece.GS || first == Piece.ID || first == Piece.SP) {
                    return coachInstruction(tag, first);
                }
                if (first == Piece.IC) {
                    return instructionCopy(tag);
                }
                if (first == Piece.PG) {
                    return permitGrant(tag);
                }
                if (first == Piece.PD) {
                    return permitDecline(tag);
                }
                break;
            default:
                if (first == Piece.ID) {
                    return action(tag);
                }
                if (first == Piece.PQ) {
                    return permitRequest(tag);
                }
                break;
        }
        throw in.error("piece " + first.word() + " does not start a message on channel " + channel);
    }

    private VisionFrame visionFrame(long tag) throws ProtocolException {
        int west = in.readInt("west score", 0, MAX_SCORE);
        int east = in.readInt("east score", 0, MAX_SCORE);
        in.endPiece();
        GameState state = null;
        long tick = -1;
        long sent = -1;
        boolean lockstep = false;
        boolean clock = false;
        FrameAuth auth = null;
        SeenObject[] objects = new SeenObject[ObjectIds.EAST_LAST - ObjectIds.BALL + 1];
        int count = 0;
        int seen = 0;
        while (in.nextPiece()) {
            Piece p = in.prefix();
            if (p == Piece.ID) {
                int id = in.readInt("object id", ObjectIds.BALL, ObjectIds.EAST_LAST);
                int flag = in.readInt("flag", ObjectIds.FLAG_OURS, ObjectIds.FLAG_BALL);
                if (flag != ObjectIds.flagOf(id)) {
                    throw in.error("flag " + flag + " does not match object id " + id + " (expected "
                            + ObjectIds.flagOf(id) + ")");
                }
                if ((seen & (1 << id)) != 0) {
                    throw in.error("object id " + id + " appears twice");
                }
                seen |= 1 << id;
                double x = in.readDouble("x");
                double y = in.readDouble("y");
                double heading = in.readDouble("heading");
                in.endPiece();
                objects[count++] = new SeenObject(id, flag, x, y, heading);
            } else if (p == Piece.GM && state == null) {
                state = gameStateCode();
                in.endPiece();
            } else if (p == Piece.TK && !clock) {
                clock = true;
                tick = in.readLong("tick", -1, Long.MAX_VALUE);
                sent = in.readLong("sent micros", -1, Long.MAX_VALUE);
                lockstep = in.remainingFields() > 0 && in.readInt("clock", 0, 1) == 1;
                in.endPiece();
            } else if (p == Piece.FA && auth == null) {
                long session = in.readLong("session", 1, Long.MAX_VALUE);
                String nonce = hex("nonce", 32, 32);
                String mac = hex("mac", 8, 64);
                in.endPiece();
                auth = new FrameAuth(session, nonce, mac);
            } else if (p == Piece.GM || p == Piece.TK || p == Piece.FA) {
                throw in.error("piece " + p.word() + " appears twice");
            } else {
                skip();
            }
        }
        List<SeenObject> list = count == objects.length ? List.of(objects) : List.of(copy(objects, count));
        return new VisionFrame(tag, west, east, list, tick, sent, state, lockstep, auth);
    }

    private static SeenObject[] copy(SeenObject[] a, int n) {
        SeenObject[] r = new SeenObject[n];
        System.arraycopy(a, 0, r, 0, n);
        return r;
    }

    private GameStateChange gameState(long tag) throws ProtocolException {
        GameState state = gameStateCode();
        in.endPiece();
        skipRest();
        return new GameStateChange(tag, state);
    }

    private GameState gameStateCode() throws ProtocolException {
        return GameState.fromCode(in.readInt("game state", 0, GameState.maxCode()));
    }

    private InstructionCopy instructionCopy(long tag) throws ProtocolException {
        long frameTag = in.readLong("frame tag", 0, Long.MAX_VALUE);
        in.endPiece();
        copyAuth = null;
        CoachInstruction body = in.nextPiece() ? coachInstruction(tag, in.prefix(), frameTag, true)
                : new CoachInstruction(tag, frameTag, null, List.of());
        return new InstructionCopy(body, copyAuth);
    }

    /** The {@code AU} piece of the instruction copy being read. */
    private ActionAuth copyAuth;

    private CoachInstruction coachInstruction(long tag, Piece first) throws ProtocolException {
        return coachInstruction(tag, first, -1, false);
    }

    /** The instruction's pieces from {@code first} on; a copy (after its {@code IC}) may carry {@code AU}. */
    private CoachInstruction coachInstruction(long tag, Piece first, long frameTag, boolean copy)
            throws ProtocolException {
        TeamStrategy team = null;
        List<PlayerInstruction> players = new ArrayList<>(4);
        List<SupportSpot> spots = List.of();
        Piece p = first;
        while (true) {
            if (p == Piece.ID) {
                int id = robotId("robot id");
                int strategy = in.readInt("strategy", 0, MAX_CODE);
                int object = in.readInt("object", 0, MAX_CODE);
                in.endPiece();
                players.add(new PlayerInstruction(id, strategy, object));
            } else if (p == Piece.GS) {
                if (team != null) {
                    throw in.error("piece GS appears twice");
                }
                int strategy = in.readInt("team strategy", 0, MAX_CODE);
                int object = in.readInt("object", 0, MAX_CODE);
                in.endPiece();
                team = new TeamStrategy(strategy, object);
            } else if (p == Piece.SP) {
                int id = robotId("robot id");
                double x = in.readDouble("x");
                double y = in.readDouble("y");
                in.endPiece();
                if (spots.isEmpty()) {
                    spots = new ArrayList<>(2);
                }
                for (SupportSpot other : spots) {
                    if (other.robotId() == id) {
                        throw in.error("two support spots for robot " + id);
                    }
                }
                spots.add(new SupportSpot(id, x, y));
            } else if (p == Piece.FR) {
                if (frameTag >= 0) {
                    throw in.error("piece FR appears twice");
                }
                frameTag = in.readLong("frame tag", 0, Long.MAX_VALUE);
                in.endPiece();
            } else if (copy && p == Piece.AU) {
                copyAuth = actionAuth(copyAuth);
            } else {
                skip();
            }
            if (!in.nextPiece()) {
                break;
            }
            p = in.prefix();
        }
        return new CoachInstruction(tag, frameTag, team, players, spots);
    }

    private Message action(long tag) throws ProtocolException {
        int fields = in.remainingFields();
        if (fields == 2) {
            int id = robotId("robot id");
            int code = in.readInt("action code", ActionOp.CODE_STOP, ActionOp.CODE_KEEP);
            in.endPiece();
            return new CodedAction(tag, id, code, authOnly());
        }
        if (fields != 4) {
            throw in.error("action piece ID needs 2 fields (id code) or 4 (id steer speed op), got " + fields);
        }
        int id = robotId("robot id");
        double steer = in.readDouble("steer");
        double speed = in.readDouble("speed");
        int op = in.readInt("op", ActionOp.MOVE, ActionOp.MOVE_AND_KICK);
        in.endPiece();
        long decision = -1;
        int passTo = 0;
        String label = null;
        ActionAuth auth = null;
        while (in.nextPiece()) {
            Piece p = in.prefix();
            if (p == Piece.AU) {
                auth = actionAuth(auth);
            } else if (p == Piece.DT && decision < 0) {
                decision = in.readLong("decision micros", 0, Long.MAX_VALUE);
                in.endPiece();
            } else if (p == Piece.PS && passTo == 0) {
                passTo = robotId("receiver id");
                in.endPiece();
            } else if (p == Piece.DS && label == null) {
                label = DisplayText.unescape(in.readRest(), in);
                in.endPiece();
            } else if (p == Piece.DT || p == Piece.PS || p == Piece.DS) {
                throw in.error("piece " + p.word() + " appears twice");
            } else {
                skip();
            }
        }
        return new RobotAction(tag, id, steer, speed, op, decision, passTo, label, auth);
    }

    /** The remaining pieces, of which only an {@code AU} is read (others are skipped); its value or {@code null}. */
    private ActionAuth authOnly() throws ProtocolException {
        ActionAuth auth = null;
        while (in.nextPiece()) {
            if (in.prefix() == Piece.AU) {
                auth = actionAuth(auth);
            } else {
                skip();
            }
        }
        return auth;
    }

    private ActionAuth actionAuth(ActionAuth before) throws ProtocolException {
        if (before != null) {
            throw in.error("piece AU appears twice");
        }
        long epoch = in.readLong("epoch", 1, Long.MAX_VALUE);
        long counter = in.readLong("counter", 1, Long.MAX_VALUE);
        String mac = hex("mac", 8, 64);
        in.endPiece();
        return new ActionAuth(epoch, counter, mac);
    }

    private String hex(String what, int min, int max) throws ProtocolException {
        String s = in.readToken(what);
        if (!ActionAuth.isHex(s, min, max)) {
            throw in.error(what + " must be " + min + "-" + max + " lower-case hex digits");
        }
        return s;
    }

    private PermitRequest permitRequest(long tag) throws ProtocolException {
        int wanted = in.readInt("wanted id", 0, ObjectIds.EAST_LAST);
        if (wanted != 0 && !ObjectIds.isRobot(wanted)) {
            throw in.error("wanted id " + wanted + " is neither 0 (any) nor a robot id 6..15");
        }
        in.endPiece();
        String name = null;
        String secret = null;
        String nonce = null;
        String proof = null;
        while (in.nextPiece()) {
            Piece p = in.prefix();
            if (p == Piece.AN || p == Piece.AP) {
                if ((p == Piece.AN ? nonce : proof) != null) {
                    throw in.error("piece " + p.word() + " appears twice");
                }
                String h = hex(p == Piece.AN ? "nonce" : "proof", 16, 64);
                in.endPiece();
                if (p == Piece.AN) {
                    nonce = h;
                } else {
                    proof = h;
                }
            } else if (p == Piece.NM) {
                if (name != null) {
                    throw in.error("piece NM appears twice");
                }
                name = in.readToken("name");
                in.endPiece();
            } else if (p == Piece.SEC) {
                if (secret != null) {
                    throw in.error("piece SEC appears twice");
                }
                secret = in.readToken("secret");
                in.endPiece();
            } else {
                skip();
            }
        }
        return new PermitRequest(tag, wanted, name, secret, nonce, proof);
    }

    private PermitGrant permitGrant(long tag) throws ProtocolException {
        int id = robotId("robot id");
        int sideCode = in.readInt("side", Side.WEST.code(), Side.EAST.code());
        Side side = Side.fromCode(sideCode);
        if (ObjectIds.sideOf(id) != side) {
            throw in.error("robot id " + id + " does not play on side " + sideCode);
        }
        CoordinationMode mode = CoordinationMode.fromCode(in.readInt("mode", 1, 2));
        in.endPiece();
        Endpoint vision = null;
        Endpoint sim = null;
        GrantAuth auth = null;
        while (in.nextPiece()) {
            Piece p = in.prefix();
            if (p == Piece.AK) {
                if (auth != null) {
                    throw in.error("piece AK appears twice");
                }
                long epoch = in.readLong("epoch", 1, Long.MAX_VALUE);
                String proof = hex("proof", 16, 64);
                in.endPiece();
                auth = new GrantAuth(epoch, proof);
            } else if (p == Piece.VS || p == Piece.SIM) {
                if ((p == Piece.VS ? vision : sim) != null) {
                    throw in.error("piece " + p.word() + " appears twice");
                }
                String host = in.readToken("host");
                int port = in.readInt("port", 1, 65535);
                in.endPiece();
                Endpoint e = new Endpoint(host, port);
                if (p == Piece.VS) {
                    vision = e;
                } else {
                    sim = e;
                }
            } else {
                skip();
            }
        }
        if (vision == null || sim == null) {
            throw in.error("permit grant needs both a VS and a SIM piece");
        }
        return new PermitGrant(tag, id, side, mode, vision, sim, auth);
    }

    private PermitDecline permitDecline(long tag) throws ProtocolException {
        int reason = in.readInt("reason", 1, MAX_CODE);
        String text = in.readRest();
        in.endPiece();
        String challenge = null;
        while (in.nextPiece()) {
            if (in.prefix() == Piece.AC) {
                if (challenge != null) {
                    throw in.error("piece AC appears twice");
                }
                challenge = hex("challenge", 16, 64);
                in.endPiece();
            } else {
                skip();
            }
        }
        return new PermitDecline(tag, reason, text, challenge);
    }

    private VisionSubscription subscription(int channel, long tag, boolean subscribe) throws ProtocolException {
        int port = in.readInt("port", 1, 65535);
        int robotId = 0;
        if (in.remainingFields() > 0) {
            robotId = in.readInt("robot id", 0, ObjectIds.EAST_LAST);
            if (robotId != 0 && !ObjectIds.isRobot(robotId)) {
                throw in.error("robot id " + robotId + " is neither 0 (none) nor a robot id 6..15");
            }
        }
        in.endPiece();
        return new VisionSubscription(channel, tag, port, robotId, subscribe, authOnly());
    }

    private Heartbeat heartbeat(int channel, long tag) throws ProtocolException {
        in.endPiece();
        skipRest();
        return new Heartbeat(channel, tag);
    }

    private int robotId(String what) throws ProtocolException {
        return in.readInt(what, ObjectIds.WEST_FIRST, ObjectIds.EAST_LAST);
    }

    private void expect(Piece wanted) throws ProtocolException {
        Piece p;
        try {
            p = in.prefix();
        } catch (ProtocolException e) {
            if (e.kind() != Kind.MALFORMED) {
                throw e;
            }
            p = null;
        }
        if (p != wanted) {
            throw in.error("bad prefix: expected " + wanted.word());
        }
    }

    /** Skips the rest of the current piece and counts it. */
    private void skip() throws ProtocolException {
        in.skipPiece();
        skipped++;
    }

    /** Skips (and counts) every remaining piece. */
    private void skipRest() throws ProtocolException {
        while (in.nextPiece()) {
            in.prefix();
            skip();
        }
    }
}
