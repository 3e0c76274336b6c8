package org.smas.teambots.host;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.IntFunction;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.hosted.HostedRobots;
import org.smas.rcs.hosted.TeamHost;
import org.smas.sim.Simulator;
import org.smas.sim.play.Match;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RelayedPilot;
import org.smas.sim.play.RobotCommand;
import org.smas.sim.play.Roster;
import org.smas.sim.play.TeamKind;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchRecorder;
import org.smas.sim.team.HostedTeams;
import org.smas.sim.team.TeamRoster;
import org.smas.teambots.OldTeamClasses;
import org.smas.teambots.Teams;

/**
 * The TeamBots host the simulator process and the RCS find by {@code ServiceLoader}: the whole side hosted in the
 * simulator plays the in-process engine's match, and five robots each hosted alone (as five RCS JVMs host them)
 * play it too unless the team draws random numbers, whose stream is then per robot.
 */
class TeamBotsHostTest {
    private static final String PATH = Teams.FOLDER.toString();

    @TempDir
    Path dir;

    @Test
    void theSimulatorAndTheRcsFindTheTeamBotsHost() {
        TeamHost host = TeamHost.of(TeamHost.Spec.parse("teambots:" + Teams.MAN_MARKING));
        assertThat(host).isInstanceOf(TeamBotsHost.class);
        assertThat(TeamHost.Spec.parse("coached:--pass-policy=design")).isNull();
        assertThat(TeamHost.Spec.parse("dmod")).isNull();
        assertThatThrownBy(() -> TeamHost.of(TeamHost.Spec.parse("rcss:Team"))).hasMessageContaining("no host for rcss");
    }

    @Test
    void aTeamNeedingAMissingMemberIsRefusedByName() throws Exception {
        OldTeamClasses.write(dir, "NeedsOctant", true);
        TeamHost host = new TeamBotsHost();
        assertThatThrownBy(() -> host.check("NeedsOctant", dir.toString()))
                .hasMessageContaining("method EDU.gatech.cc.is.util.Vec2.octant()I (used by NeedsOctant)")
                .hasMessageContaining("refused before kick-off");
        assertThatThrownBy(() -> host.check("NoSuchTeam", PATH)).hasMessageContaining("NoSuchTeam");
        assertThatThrownBy(() -> host.check(Teams.MAN_MARKING, null)).hasMessageContaining("--team-path");
        assertThatThrownBy(() -> host.check(Teams.MAN_MARKING, dir.resolve("none").toString()))
                .hasMessageContaining("--team-path");
    }

    @Test
    void theHostedTeamsConsoleLinesGoToTheConsoleFile() throws Exception {
        MatchSetup setup = setup(3);
        Path console = dir.resolve(HostedTeams.CONSOLE_LOG);
        HostedTeams hosted = HostedTeams.of("dmod", "teambots:" + Teams.COMMENTATOR, PATH, console);
        hosted.check();
        play(setup, hosted.over(setup, TeamRoster.of(setup, null)), dir.resolve("match.log"));
        hosted.finish();
        // System.out at the kick-off, System.err at the final whistle, prefixed with the side
        List<String> lines = Files.readAllLines(console);
        assertThat(lines).hasSize(10);
        assertThat(lines.subList(0, 5)).allMatch(l -> l.matches("east: robot [0-4]: kick-off"));
        assertThat(lines.subList(5, 10)).allMatch(l -> l.matches("east: robot [0-4]: final whistle at 14975 ms"));
    }

    @Test
    void aLabelIsCleanedOnceAsTheTeamSetsIt() throws Exception {
        MatchSetup setup = setup(3);
        Path record = dir.resolve("labels.log");
        HostedTeams hosted = HostedTeams.of("dmod", "teambots:" + Teams.COMMENTATOR, PATH, (Path) null);
        play(setup, hosted.over(setup, TeamRoster.of(setup, null)), record);
        hosted.finish();
        // the team's label "chases \u2192 ball" is shown, and recorded, in printable ASCII
        assertThat(Files.readAllLines(record)).filteredOn(l -> l.startsWith("DS ")).hasSize(5)
                .allMatch(l -> l.matches("DS \\d+ 1[1-5] chases \\? ball"));
    }

    @Test
    void fiveRobotsHostedOneByOnePlayTheHostedMatchWithoutRandomness() throws Exception {
        byte[][] logs = wholeSideThenRobotByRobotTwice(Teams.MAN_MARKING);
        assertThat(logs[1]).isEqualTo(logs[0]);
    }

    @Test
    void robotsHostedOneByOneDrawTheirOwnRandomNumbersReproducibly() throws Exception {
        byte[][] logs = wholeSideThenRobotByRobotTwice(Teams.FAST_BREAK);
        assertThat(logs[2]).isEqualTo(logs[1]);
        assertThat(logs[1]).isNotEqualTo(logs[0]);
    }

    /** The records of the same match with east hosted whole in the simulator, then robot by robot, twice. */
    private byte[][] wholeSideThenRobotByRobotTwice(String className) throws Exception {
        MatchSetup setup = setup(4);
        Path whole = dir.resolve("whole.log");
        play(setup, HostedTeams.of("dmod", "teambots:" + className, PATH, (Path) null).over(setup, TeamRoster.of(setup, null)),
                whole);
        Path a = dir.resolve("a.log");
        Path b = dir.resolve("b.log");
        play(setup, robotByRobot(setup, className), a);
        play(setup, robotByRobot(setup, className), b);
        return new byte[][] {Files.readAllBytes(whole), Files.readAllBytes(a), Files.readAllBytes(b)};
    }

    private static MatchSetup setup(long seed) {
        return new MatchSetup(seed, 0.25, MatchSetup.DEFAULT_TICK_MS, TeamKind.DMOD, TeamKind.REMOTE, true);
    }

    /** East's robots each hosted alone, with a loader of its own, as five RCS JVMs host them. */
    private static Roster robotByRobot(MatchSetup setup, String className) {
        TeamHost host = new TeamBotsHost();
        Roster base = TeamRoster.of(setup, null);
        List<HostedRobots> robots = new ArrayList<>();
        IntFunction<HostedRobots> one = id -> host.host(className, PATH, Side.EAST, new int[] {id}, setup.seed(),
                setup.tickMs(), line -> { });
        return new Roster() {
            @Override
            public Pilot apply(int id) {
                if (ObjectIds.sideOf(id) != Side.EAST) {
                    return base.apply(id);
                }
                HostedRobots r = one.apply(id);
                robots.add(r);
                return new Pilot() {
                    @Override
                    public RobotCommand decide(VisionFrame frame) {
                        var c = r.decide(id, frame);
                        return c == null ? null : new RobotCommand(c.heading(), c.speed(), c.kick());
                    }

                    @Override
                    public String displayString() {
                        return r.displayString(id); // as an RCS sends it with its action (DS piece)
                    }
                };
            }

            @Override
            public RelayedPilot relayed(int id) {
                return ObjectIds.sideOf(id) == Side.EAST ? null : base.relayed(id);
            }
        };
    }

    private static void play(MatchSetup setup, Roster roster, Path record) throws Exception {
        Match match = new Match(setup, roster);
        try (MatchRecorder rec = MatchRecorder.open(record, new ProtocolCodec(),
                new LogHeader(setup, null, Simulator.version()))) {
            while (!match.finished()) {
                match.decide();
                rec.recordTick(match);
                match.advance();
            }
            rec.finish(match);
        }
    }
}
