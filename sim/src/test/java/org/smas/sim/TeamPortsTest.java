package org.smas.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.smas.auth.ActionSigner;
import org.smas.auth.ActionVerifier.Verdict;
import org.smas.auth.CopySigner;
import org.smas.auth.Session;
import org.smas.auth.TeamSecret;
import org.smas.protocol.ActionOp;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.RobotAction;
import org.smas.protocol.Side;
import org.smas.protocol.TeamStrategy;
import org.smas.sim.net.DropReason;
import org.smas.sim.play.TeamKind;
import org.smas.sim.team.TeamRoster;
import org.smas.transport.UdpTransport;
import org.smas.vision.VisionOptions;

/**
 * Two coached teams, each on its own ports under its own secret: one team's RCS (which holds its own team's secret)
 * cannot act for the other side's robots on either port, and one team's coach cannot put copies on the other's
 * record; each team's own signed actions and copies are taken.
 */
@Timeout(30)
class TeamPortsTest {
    private static final TeamSecret WEST = TeamSecret.of("west-team-secret");
    private static final TeamSecret EAST = TeamSecret.of("east-team-secret");
    private static final long EPOCH = 1_765_540_000_000L;

    private final Session session = Session.fresh();
    private final MatchEngine engine;
    private final TeamPorts westPorts;
    private final TeamPorts eastPorts;
    private final UdpTransport sender;

    TeamPortsTest() throws Exception {
        SimConfig config = SimConfig.builder().headless(true)
                .game(new SimConfig.Game(3, 1, 25, ClockMode.LOCKSTEP, TeamKind.REMOTE, TeamKind.REMOTE, null))
                .anyLoopbackPorts().outputs(null, null).build();
        EngineSettings settings = config.engineSettings();
        engine = new MatchEngine(settings, TeamRoster.of(settings.setup(), null));
        westPorts = open(WEST, Side.WEST);
        eastPorts = open(EAST, Side.EAST);
        sender = UdpTransport.bind("127.0.0.1", 0, null);
    }

    private TeamPorts open(TeamSecret secret, Side side) throws Exception {
        return TeamPorts.open(engine, VisionOptions.defaults().withBind("127.0.0.1", 0), "127.0.0.1", 0, secret,
                session, NetworkSettings.defaults(), id -> ObjectIds.isRobot(id) && ObjectIds.sideOf(id) == side,
                engine.instructions(side), "");
    }

    @AfterEach
    void close() {
        sender.close();
        westPorts.close();
        eastPorts.close();
    }

    private void send(Object message, TeamPorts to) {
        sender.send((org.smas.protocol.Message) message,
                new InetSocketAddress("127.0.0.1", to.actions().localPort()));
    }

    private static RobotAction action(int robot) {
        return new RobotAction(1, robot, 0, 1, ActionOp.MOVE_AND_KICK, -1);
    }

    private static long count(TeamPorts p, Verdict v) {
        return p.authGate().count(v);
    }

    @Test
    void oneTeamsRcsCannotActForTheOtherSidesRobots() {
        // an east RCS signs for west robot 6 with the only secret it has: its own team's
        ActionSigner eastSignsForWest = new ActionSigner(EAST, 6, EPOCH, session);
        send(eastSignsForWest.sign(action(6)), eastPorts);
        send(eastSignsForWest.sign(action(6)), westPorts);
        // each team's own robots, signed under its own secret
        send(new ActionSigner(EAST, 11, EPOCH, session).sign(action(11)), eastPorts);
        send(new ActionSigner(WEST, 7, EPOCH, session).sign(action(7)), westPorts);
        await().atMost(Duration.ofSeconds(10)).until(() -> (long) eastPorts.refusals().get("refused_other_team") == 1
                && count(westPorts, Verdict.BAD_MAC) == 1 && count(eastPorts, Verdict.NEW_PERMIT) == 1
                && count(westPorts, Verdict.NEW_PERMIT) == 1);
        assertThat(reached(6)).isZero();
        assertThat(reached(7)).isEqualTo(1);
        assertThat(reached(11)).isEqualTo(1);
        assertThat(westPorts.refusals()).containsEntry("refused_other_team", 0L);
    }

    @Test
    void eachCoachsCopiesGoOnlyToItsOwnSide() {
        InstructionCopy eastPlan = new InstructionCopy(new CoachInstruction(0, 0, new TeamStrategy(5, 12),
                List.of(new PlayerInstruction(11, 3, 12))));
        CopySigner eastCoach = new CopySigner(EAST, EPOCH);
        eastCoach.useSession(session);
        send(eastCoach.sign(eastPlan), westPorts); // on the other team's port: not under its secret
        send(eastCoach.sign(eastPlan), eastPorts);
        await().atMost(Duration.ofSeconds(10)).until(() -> refusedCopies(westPorts).get("bad_mac").equals(1L)
                && arrived(Side.EAST) == 1);
        assertThat(arrived(Side.WEST)).isZero();
        assertThat(refusedCopies(eastPorts)).containsEntry("bad_mac", 0L);
    }

    /** Actions for the robot that got through the gates to the engine's intake (no frame sent yet: unknown frame). */
    private long reached(int robot) {
        return engine.intake().acceptedFrom(robot) + engine.intake().droppedFor(robot, DropReason.UNKNOWN_FRAME);
    }

    /** Copies the side's intake took (the engine has sent no frame yet: each counts as answering an unknown one). */
    private long arrived(Side side) {
        return engine.instructions(side).accepted() + engine.instructions(side).unknownFrame();
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Object> refusedCopies(TeamPorts p) {
        return (Map<String, Object>) p.refusals().get("instruction_copies_refused");
    }
}
