package org.smas.sim.record;

import java.io.BufferedWriter;
import java.io.Closeable;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPOutputStream;
import java.util.List;
import java.util.function.IntUnaryOperator;
import org.smas.protocol.ActionOp;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.sim.play.DisplayString;
import org.smas.sim.play.Match;
import org.smas.sim.play.RobotCommand;
import org.smas.sim.world.World;

/**
 * Writes a match log: the {@link LogHeader}, then per tick the tick's frame and the command every robot got,
 * as protocol lines ({@code CH 1} frame tagged with the tick, {@code CH 7} actions tagged with the tick, a pass
 * kick with its pass label {@code PS receiver}), then
 * the coach's instructions taken at that tick, if any ({@code CH 2} instruction copies tagged with the tick,
 * {@code IC} = the tick of the frame they answer, no signature), then any robot's display string that changed at
 * that tick ({@link DisplayLine}: none in matches without TeamBots teams), then the final frame and an {@code # end}
 * line. Only deterministic data: no wall-clock values, so two runs of the
 * same match write the same bytes. Flushed every {@link #FLUSH_TICKS} ticks and on close: a killed simulator
 * loses at most about a second.
 *
 * <p>A file name ending in {@code .gz} writes the log gzip-compressed (about a tenth of the size).
 *
 * <p>Written from the match thread; {@link #close()} may come from a shutdown hook, hence the lock.
 */
public final class MatchRecorder implements Closeable {
    /** One simulated second at the default 25 ms step. */
    public static final int FLUSH_TICKS = 40;

    private final Writer out;
    private final ProtocolCodec codec;
    private final StringBuilder line = new StringBuilder(1024);
    /** The display string last recorded per robot (none at the start). */
    private final String[] labels = new String[World.ROBOTS];
    private long ticksSinceFlush;
    private boolean closed;

    public MatchRecorder(Writer out, ProtocolCodec codec, LogHeader header) throws IOException {
        this.out = out;
        this.codec = codec;
        java.util.Arrays.fill(labels, DisplayString.NONE);
        header.writeTo(out);
        out.flush();
    }

    public static MatchRecorder open(Path file, ProtocolCodec codec, LogHeader header) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        OutputStream raw = Files.newOutputStream(file);
        if (file.getFileName().toString().endsWith(".gz")) {
            // sync flush: what was flushed can be read back even when the writer is killed
            raw = new GZIPOutputStream(raw, 1 << 16, true);
        }
        return new MatchRecorder(new BufferedWriter(new OutputStreamWriter(raw, StandardCharsets.UTF_8), 1 << 16),
                codec, header);
    }

    /** No robot kicks on a pass order (built-in teams only). */
    private static final IntUnaryOperator NO_PASSES = id -> 0;

    /** Records a decided tick: its frame and the command each robot got. */
    public void recordTick(Match match) {
        recordTick(match, List.of(), NO_PASSES);
    }

    /**
     * Records a decided tick: its frame, the command each robot got — with the pass label {@code PS r} when its
     * kick is a pass to r ({@code passTo}: robot id → receiver, 0 for none) — and the coach's instructions taken at
     * it, as the engine hands them over (TAG: this tick; frame tag: the tick of the frame they answer).
     */
    public synchronized void recordTick(Match match, List<CoachInstruction> instructions, IntUnaryOperator passTo) {
        if (closed) {
            return;
        }
        VisionFrame frame = match.frame();
        line.setLength(0);
        codec.encodeTo(frame, line);
        line.append('\n');
        for (int i = 0; i < World.ROBOTS; i++) {
            RobotCommand c = match.command(i);
            int id = World.idOf(i);
            codec.encodeTo(action(frame.tick(), id, c, c.kick() ? passTo.applyAsInt(id) : 0), line);
            line.append('\n');
        }
        for (CoachInstruction c : instructions) {
            codec.encodeTo(new InstructionCopy(c), line);
            line.append('\n');
        }
        for (int i = 0; i < World.ROBOTS; i++) {
            String label = match.displayString(i);
            if (!label.equals(labels[i])) {
                labels[i] = label;
                new DisplayLine(frame.tick(), World.idOf(i), label).appendTo(line);
                line.append('\n');
            }
        }
        write();
        if (++ticksSinceFlush >= FLUSH_TICKS) {
            flush();
        }
    }

    /** The command as a protocol action line (tag = tick, no decision time, no pass label). */
    public static RobotAction action(long tick, int robotId, RobotCommand c) {
        return action(tick, robotId, c, 0);
    }

    /** The command as a protocol action line with its pass label ({@code PS passTo}; 0: none). */
    public static RobotAction action(long tick, int robotId, RobotCommand c, int passTo) {
        return new RobotAction(tick, robotId, c.heading(), c.speed(),
                c.kick() ? ActionOp.MOVE_AND_KICK : ActionOp.MOVE, -1, passTo);
    }

    /** Records the frame after the last tick and the end line, and closes. */
    public synchronized void finish(Match match) {
        if (closed) {
            return;
        }
        line.setLength(0);
        codec.encodeTo(match.frame(), line);
        line.append('\n');
        line.append(LogHeader.END_PREFIX).append(" ticks=").append(match.tick())
                .append(" score=").append(match.scoreWest()).append('-').append(match.scoreEast()).append('\n');
        write();
        close();
    }

    private void write() {
        try {
            out.append(line);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the match log", e);
        }
    }

    public synchronized void flush() {
        if (closed) {
            return;
        }
        ticksSinceFlush = 0;
        try {
            out.flush();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the match log", e);
        }
    }

    /** Flushes and closes without an end line (the log then reads as truncated). */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        try {
            out.close();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot close the match log", e);
        }
    }
}
