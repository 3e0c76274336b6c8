package org.smas.sim.replay;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.RobotAction;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.sim.play.Match;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.RelayedPilot;
import org.smas.sim.play.RobotCommand;
import org.smas.sim.play.Roster;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchLogReader;
import org.smas.sim.record.MatchRecorder;
import org.smas.sim.world.World;

/**
 * Re-simulates a match from its log, headless: the seed and setup from the header, the recorded commands for
 * remote robots, the in-process brains for built-in ones; checks every recorded frame and every built-in
 * robot's action against the replay and stops at the first difference.
 */
public final class ReplayVerifier {
    private final ProtocolCodec codec;
    private final Roster.Factory rosters;

    public ReplayVerifier(ProtocolCodec codec, Roster.Factory rosters) {
        this.codec = codec;
        this.rosters = rosters;
    }

    /**
     * Verifies a log. {@code fclDirOverride} replaces the rule directory named in the header when not
     * {@code null}.
     */
    public ReplayReport verify(MatchLogReader log, Path fclDirOverride) throws IOException {
        LogHeader header = log.header();
        MatchSetup setup = header.setup();
        Path fcl = fclDirOverride != null ? fclDirOverride : header.fclDir() == null ? null : Path.of(header.fclDir());
        Roster roster = rosters.create(setup, fcl);
        Match match = new Match(setup, roster);
        StringBuilder replayed = new StringBuilder(1024);
        long verified = 0;
        int[] passLabels = new int[World.ROBOTS];
        MatchLogReader.TickLines tick;
        while ((tick = log.next(World.ROBOTS)) != null) {
            replayed.setLength(0);
            codec.encodeTo(match.frame(), replayed);
            if (!tick.frame().contentEquals(replayed)) {
                return diverged(match, verified, frameDifference(match.tick(), tick.frame(), match.frame()));
            }
            if (tick.actions().isEmpty()) {
                // the frame after the last tick played (the match ran to its end or was ended early)
                verified = match.tick();
                break;
            }
            if (match.finished()) {
                return diverged(match, verified, new Divergence(match.tick(), -1,
                        "log goes on after the match's last tick " + match.totalTicks()));
            }
            if (tick.actions().size() != World.ROBOTS) {
                return diverged(match, verified, new Divergence(match.tick(), -1,
                        "recorded " + tick.actions().size() + " actions, expected " + World.ROBOTS));
            }
            Divergence bad = checkInstructions(match.tick(), tick.instructions());
            if (bad == null) {
                bad = checkDisplays(match.tick(), tick.displays());
            }
            if (bad != null) {
                return diverged(match, verified, bad);
            }
            bad = feedRemote(match.tick(), tick.actions(), roster, passLabels);
            if (bad != null) {
                return diverged(match, verified, bad);
            }
            match.decide();
            bad = checkActions(match, tick.actions(), passLabels);
            if (bad != null) {
                return diverged(match, verified, bad);
            }
            match.advance();
            verified = match.tick();
        }
        if (!log.truncated() && log.endLine() == null && log.next(World.ROBOTS) != null) {
            return diverged(match, verified, new Divergence(match.tick(), -1,
                    "log goes on after the frame that follows the last tick"));
        }
        if (!log.truncated() && log.endLine() != null) {
            Divergence end = checkEnd(log.endLine(), match);
            if (end != null) {
                return diverged(match, verified, end);
            }
        }
        return new ReplayReport(verified, log.truncated(), null, match.scoreWest(), match.scoreEast());
    }

    /**
     * Display strings are the team's own (not re-simulated: the team does not run in a replay); each line must be of
     * this tick and a robot.
     */
    private static Divergence checkDisplays(long tick, List<String> lines) {
        for (String line : lines) {
            try {
                RecordedMatch.display(line, tick);
            } catch (IllegalArgumentException e) {
                return new Divergence(tick, -1, e.getMessage());
            }
        }
        return null;
    }

    private static final java.util.regex.Pattern END = java.util.regex.Pattern.compile(
            java.util.regex.Pattern.quote(LogHeader.END_PREFIX) + " ticks=(\\d{1,18}) score=(\\d{1,9})-(\\d{1,9})");

    /** The end line must be {@code # end ticks=N score=W-E} with the replay's own ticks and score. */
    private static Divergence checkEnd(String line, Match match) {
        java.util.regex.Matcher m = END.matcher(line.strip());
        if (!m.matches()) {
            return new Divergence(match.tick(), -1, "end line '" + line + "' is not '" + LogHeader.END_PREFIX
                    + " ticks=N score=W-E'");
        }
        long ticks = Long.parseLong(m.group(1));
        int west = Integer.parseInt(m.group(2));
        int east = Integer.parseInt(m.group(3));
        if (ticks != match.tick() || west != match.scoreWest() || east != match.scoreEast()) {
            return new Divergence(match.tick(), -1, "end line '" + line + "' says " + ticks + " ticks, score " + west
                    + "-" + east + "; the replay has " + match.tick() + " ticks, score " + match.scoreWest() + "-"
                    + match.scoreEast());
        }
        return null;
    }

    private static ReplayReport diverged(Match match, long verified, Divergence d) {
        return new ReplayReport(verified, false, d, match.scoreWest(), match.scoreEast());
    }

    /**
     * Hands the recorded commands of remote robots to their pilots, and notes their pass labels ({@code PS}: only
     * a remote robot's kick has one; records written before labels have none).
     */
    private Divergence feedRemote(long t, List<String> actions, Roster roster, int[] passLabels) {
        java.util.Arrays.fill(passLabels, 0);
        for (String line : actions) {
            RobotAction a = decodeAction(line);
            if (a == null) {
                return new Divergence(t, -1, "unreadable action line '" + line + "'");
            }
            RelayedPilot relay = roster.relayed(a.robotId());
            if (relay != null) {
                relay.set(new RobotCommand(a.steer(), a.speed(), a.kick()));
                passLabels[World.indexOf(a.robotId())] = a.kick() ? a.passTo() : 0;
            }
        }
        return null;
    }

    /**
     * The coach's recorded instructions are not re-simulated (the coach is not part of the replay: its effect is in
     * the remote robots' recorded actions); each must still be an instruction copy of its tick.
     */
    private Divergence checkInstructions(long t, List<String> lines) {
        for (String line : lines) {
            Message m;
            try {
                m = codec.decode(line);
            } catch (ProtocolException e) {
                m = null;
            }
            if (!(m instanceof InstructionCopy c) || c.tag() != t) {
                return new Divergence(t, -1, "unreadable instruction line '" + line + "'");
            }
        }
        return null;
    }

    /** Built-in robots must have decided exactly what was recorded (remote ones: with their pass labels). */
    private Divergence checkActions(Match match, List<String> actions, int[] passLabels) {
        StringBuilder sb = new StringBuilder(64);
        for (int i = 0; i < World.ROBOTS; i++) {
            sb.setLength(0);
            codec.encodeTo(MatchRecorder.action(match.tick(), World.idOf(i), match.command(i), passLabels[i]), sb);
            if (!actions.get(i).contentEquals(sb)) {
                return new Divergence(match.tick(), World.idOf(i),
                        "action recorded '" + actions.get(i) + "', replayed '" + sb + "'");
            }
        }
        return null;
    }

    private RobotAction decodeAction(String line) {
        try {
            Message m = codec.decode(line);
            return m instanceof RobotAction a ? a : null;
        } catch (ProtocolException e) {
            return null;
        }
    }

    private Divergence frameDifference(long t, String recordedLine, VisionFrame replayed) {
        VisionFrame recorded;
        try {
            Message m = codec.decode(recordedLine);
            if (!(m instanceof VisionFrame f)) {
                return new Divergence(t, -1, "expected a frame line, found '" + recordedLine + "'");
            }
            recorded = f;
        } catch (ProtocolException e) {
            return new Divergence(t, -1, "unreadable frame line (" + e.getMessage() + ")");
        }
        if (recorded.tag() != replayed.tag() || recorded.tick() != replayed.tick()) {
            return new Divergence(t, -1, "recorded frame of tick " + recorded.tick() + ", replayed tick " + replayed.tick());
        }
        if (recorded.scoreWest() != replayed.scoreWest() || recorded.scoreEast() != replayed.scoreEast()) {
            return new Divergence(t, -1, "score recorded " + recorded.scoreWest() + "-" + recorded.scoreEast()
                    + ", replayed " + replayed.scoreWest() + "-" + replayed.scoreEast());
        }
        for (SeenObject r : replayed.objects()) {
            SeenObject o = recorded.object(r.id());
            if (o == null) {
                return new Divergence(t, r.id(), "missing from the log");
            }
            if (!o.equals(r)) {
                return new Divergence(t, r.id(), "recorded " + describe(o) + ", replayed " + describe(r));
            }
        }
        if (recorded.objects().size() != replayed.objects().size()) {
            return new Divergence(t, -1, "recorded " + recorded.objects().size() + " objects, replayed "
                    + replayed.objects().size());
        }
        return new Divergence(t, -1, "frame text differs: recorded '" + recordedLine + "'");
    }

    private static String describe(SeenObject o) {
        return "(" + o.x() + ", " + o.y() + ", " + o.heading() + ")";
    }
}
