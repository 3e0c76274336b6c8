package org.smas.teambots.host;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.Side;
import org.smas.sim.Simulator;
import org.smas.sim.play.Match;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Roster;
import org.smas.sim.play.TeamKind;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchRecorder;
import org.smas.sim.team.HostedTeams;
import org.smas.sim.team.TeamRoster;
import org.smas.sim.world.World;

/**
 * A headless in-process match of a TeamBots team against a built-in team, as fast as it runs (lockstep): what
 * {@code smas teambots check} plays and the tests measure. The team is hosted as in every match
 * ({@link HostedTeams}). The record, when asked for, is the simulator's own match log (the TeamBots side written as
 * {@code remote}), so {@code smas replay} verifies it.
 *
 * @param team     the TeamBots team
 * @param side     the side it plays
 * @param opponent the built-in team on the other side
 * @param seed     the match seed (ball noise and the team's randomness)
 * @param minutes  match length
 */
public record TeamBotsMatch(TeamBotsTeam team, Side side, TeamKind opponent, long seed, double minutes) {

    /**
     * How a match went.
     *
     * @param displayStrings the label each robot of the team shows at the end, as the simulator shows it ("" for
     *                       none)
     */
    public record Result(int scoreWest, int scoreEast, long ticks, double simulatedSeconds, long wallNanos,
                         long cpuNanos, long failures, List<String> console, List<String> displayStrings) {

        /** Simulated time over wall time. */
        public double speedUp() {
            return simulatedSeconds * 1e9 / Math.max(1, wallNanos);
        }

        /** Simulated time over the match thread's CPU time: the speed on one core of its own. */
        public double speedUpPerCore() {
            return simulatedSeconds * 1e9 / Math.max(1, cpuNanos);
        }
    }

    public TeamBotsMatch {
        if (opponent == TeamKind.REMOTE) {
            throw new IllegalArgumentException("the opponent must be a built-in team");
        }
    }

    /** Plays the match, writing its record to {@code record} unless {@code null}. */
    public Result play(Path record) throws IOException {
        List<String> console = new ArrayList<>();
        TeamKind west = side == Side.WEST ? TeamKind.REMOTE : opponent;
        TeamKind east = side == Side.EAST ? TeamKind.REMOTE : opponent;
        MatchSetup setup = new MatchSetup(seed, minutes, MatchSetup.DEFAULT_TICK_MS, west, east, true);
        HostedTeams hosted = HostedTeams.of(side == Side.WEST ? team.label() : opponent.label(),
                side == Side.EAST ? team.label() : opponent.label(), team.path().spec(), console::add);
        ThreadMXBean cpu = ManagementFactory.getThreadMXBean();
        long start = System.nanoTime();
        long startCpu = cpu.getCurrentThreadCpuTime();
        Roster roster = hosted.over(setup, TeamRoster.of(setup, null));
        Match match = new Match(setup, roster);
        // the header names the hosted team (west_team / east_team), as the simulator's own records do
        try (MatchRecorder rec = record == null ? null
                : MatchRecorder.open(record, new ProtocolCodec(), LogHeader.of(setup, null, Simulator.version(), roster))) {
            while (!match.finished()) {
                match.decide();
                if (rec != null) {
                    rec.recordTick(match);
                }
                match.advance();
            }
            if (rec != null) {
                rec.finish(match);
            }
        } finally {
            hosted.finish();
        }
        long wall = System.nanoTime() - start;
        long cpuTime = cpu.getCurrentThreadCpuTime() - startCpu;
        List<String> labels = new ArrayList<>();
        for (int n = 0; n < ObjectIds.TEAM_SIZE; n++) {
            labels.add(match.displayString(World.indexOf(ObjectIds.firstId(side) + n)));
        }
        return new Result(match.scoreWest(), match.scoreEast(), match.tick(), match.tick() * setup.dt(), wall,
                cpuTime, hosted.failures(side), List.copyOf(console), List.copyOf(labels));
    }
}
