package org.smas.sim.testing;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.Set;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.GameState;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;
import org.smas.protocol.VisionFrame;
import org.smas.sim.net.FramePublisher;
import org.smas.protocol.ProtocolCodec;
import org.smas.sim.EngineSettings;
import org.smas.sim.MatchEngine;
import org.smas.sim.MatchListener;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchRecorder;
import org.smas.sim.team.TeamRoster;

/** Match logs for tests, recorded by playing a real match headless: the engine, the built-in teams, the recorder. */
public final class LogFixtures {
    private LogFixtures() {
    }

    /** A recorded match and what the engine showed after every tick it played. */
    public record Played(Path log, MatchEngine engine, List<WorldSnapshot> snapshots) {
        /** The engine's snapshot of a tick (the state after {@code tick} ticks). */
        public WorldSnapshot at(long tick) {
            for (WorldSnapshot s : snapshots) {
                if (s.time().tick() == tick) {
                    return s;
                }
            }
            throw new IllegalArgumentException("no snapshot of tick " + tick);
        }
    }

    /** Plays baseline against dmod for {@code minutes} with the in-process engine and records it to {@code log}. */
    public static Played play(Path log, long seed, double minutes) throws IOException {
        return play(log, seed, minutes, Long.MAX_VALUE);
    }

    /** As {@link #play(Path, long, double)}, ended from outside once {@code endAfter} ticks are played. */
    public static Played play(Path log, long seed, double minutes, long endAfter) throws IOException {
        EngineSettings settings = EngineSettings.inProcess(MatchSetup.of(seed, minutes, TeamKind.BASELINE, TeamKind.DMOD));
        MatchEngine engine = new MatchEngine(settings, TeamRoster.of(settings.setup(), null));
        List<WorldSnapshot> seen = new CopyOnWriteArrayList<>();
        engine.addListener(new MatchListener() {
            @Override
            public void afterTick(WorldSnapshot s) {
                if (s.time().state() != GameState.WAITING && (seen.isEmpty() || seen.get(seen.size() - 1).time().tick() != s.time().tick())) {
                    seen.add(s);
                }
                if (s.time().tick() >= endAfter) {
                    engine.end();
                }
            }

            @Override
            public void onStateChange(GameState from, GameState to) {
            }
        });
        engine.recordTo(MatchRecorder.open(log, new ProtocolCodec(), new LogHeader(settings.setup(), null, "test")));
        engine.run();
        return new Played(log, engine, List.copyOf(seen));
    }
    public static final long PASS_ORDERED = 100;
    public static final long PASS_ENDED = 200;
    private static final java.net.InetSocketAddress COACH = java.net.InetSocketAddress.createUnresolved("coach", 1);

    private static CoachInstruction decision(long tick, long frameTag) {
        if (tick == PASS_ORDERED) {
            return new CoachInstruction(900, frameTag, new TeamStrategy(5, 7),
                    List.of(new PlayerInstruction(9, 3, 7), new PlayerInstruction(7, 5, 9)),
                    List.of(new SupportSpot(8, 0.4, -0.3)));
        }
        if (tick == PASS_ENDED) {
            return new CoachInstruction(901, frameTag, new TeamStrategy(0, 0),
                    List.of(new PlayerInstruction(9, 6, 0), new PlayerInstruction(7, 2, 0)));
        }
        return new CoachInstruction(tick, frameTag, null, List.of()); // lockstep: nothing new
    }

    /**
     * Plays 300 ticks of baseline against dmod with a scripted coach answering every running frame (as
     * {@code InMemoryLinks} does): at tick {@link #PASS_ORDERED} it orders 9 to pass to 7 with 8 getting open at
     * (0.4, -0.3), at {@link #PASS_ENDED} it ends the pass. Returns the live snapshots.
     */
    public static List<WorldSnapshot> playCoached(Path log) throws IOException {
        EngineSettings settings = EngineSettings.inProcess(MatchSetup.of(5, 0.125, TeamKind.BASELINE, TeamKind.DMOD));
        MatchSetup setup = settings.setup();
        MatchEngine engine = new MatchEngine(settings, TeamRoster.of(setup, null));
        ProtocolCodec codec = new ProtocolCodec();
        engine.publishTo(new FramePublisher() {
            @Override
            public void publish(VisionFrame frame) {
                if (frame.state() == GameState.RUNNING) {
                    InstructionCopy copy = new InstructionCopy(decision(frame.tick(), frame.tag()));
                    try {
                        // through the codec, as the datagram would go
                        engine.instructions().onMessage(codec.decode(codec.encode(copy)), COACH);
                    } catch (Exception e) {
                        throw new AssertionError(e);
                    }
                }
            }

            @Override
            public Set<Integer> subscribedRobots() {
                return Set.of();
            }
        });
        List<WorldSnapshot> seen = new CopyOnWriteArrayList<>();
        engine.addListener(new MatchListener() {
            @Override
            public void afterTick(WorldSnapshot s) {
                seen.add(s);
            }

            @Override
            public void onStateChange(GameState from, GameState to) {
            }
        });
        engine.recordTo(MatchRecorder.open(log, codec, new LogHeader(setup, null, "test")));
        engine.run();
        return seen;
    }

}
