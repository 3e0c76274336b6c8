package org.smas.coach;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.smas.coach.permits.PermitView;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Endpoint;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Side;
import org.smas.protocol.Strategy;
import org.smas.protocol.TeamStrategy;

/** A coach started in-process, as the control panel does, with a stand-in vision system and robots. */
class CoachTest {

    private static final Duration WAIT = Duration.ofSeconds(10);
    private final List<AutoCloseable> open = new ArrayList<>();
    private FakeVision vision;

    @BeforeEach
    void visionSystem() throws Exception {
        vision = keep(new FakeVision());
    }

    @AfterEach
    void closeAll() throws Exception {
        for (int i = open.size() - 1; i >= 0; i--) {
            open.get(i).close();
        }
    }

    private <T extends AutoCloseable> T keep(T t) {
        open.add(t);
        return t;
    }

    private Coach coach(CoordinationMode mode) {
        Coach c = keep(Coach.start(CoachConfig.builder().port(0).vision(vision.endpoint())
                .sim(new Endpoint("127.0.0.1", 40123)).mode(mode).build()));
        await().atMost(WAIT).until(() -> vision.subscriberCount() == 1);
        return c;
    }

    private FakeRobot robot(Coach coach, int wanted) throws Exception {
        FakeRobot r = keep(new FakeRobot(coach.port())).ask(wanted);
        await().atMost(WAIT).until(() -> r.grant() != null);
        return r;
    }

    @Test
    void grantCarriesTheEndpointsAndShowsInThePermitTable() throws Exception {
        Coach coach = coach(CoordinationMode.SYNCHRONIZED);
        FakeRobot r = robot(coach, 0);
        PermitGrant g = r.grant();
        assertThat(g.robotId()).isEqualTo(6);
        assertThat(g.side()).isEqualTo(Side.WEST);
        assertThat(g.vision()).isEqualTo(vision.endpoint());
        assertThat(g.sim()).isEqualTo(new Endpoint("127.0.0.1", 40123));
        assertThat(coach.permitsHeld()).isEqualTo(1);
        assertThat(coach.permits()).singleElement().satisfies(p -> {
            assertThat(p.robotId()).isEqualTo(6);
            assertThat(p.connected()).isTrue();
            assertThat(p.name()).isEqualTo("fake");
            assertThat(p.role()).isEqualTo(Strategy.SWEEPER);
        });
        r.close();
        await().atMost(WAIT).until(() -> coach.permitsHeld() == 0);
        assertThat(coach.permits()).singleElement().satisfies(p -> assertThat(p.connected()).isFalse());
    }

    @Test
    void lockstepFramesAreAnsweredToEveryRobotWithTheirTag() throws Exception {
        Coach coach = coach(CoordinationMode.SYNCHRONIZED);
        FakeRobot a = robot(coach, 0);
        FakeRobot b = robot(coach, 0);
        for (long tag = 1; tag <= 5; tag++) {
            long t = tag;
            vision.send(Frames.frame().lockstep().tag(t));
            await().atMost(WAIT).until(() -> a.instructions().stream().anyMatch(i -> i.frameTag() == t)
                    && b.instructions().stream().anyMatch(i -> i.frameTag() == t));
        }
        assertThat(a.instructions()).extracting(CoachInstruction::frameTag).containsExactly(1L, 2L, 3L, 4L, 5L);
        // the first answer also welcomes both robots with their roles
        assertThat(a.instructions().get(0).forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.SWEEPER, 0));
        assertThat(a.instructions().get(0).forRobot(7)).isEqualTo(new PlayerInstruction(7, Strategy.OFFSIDE, 0));
        assertThat(a.instructions().get(1).players()).isEmpty();
        assertThat(coach.stats().frames()).isEqualTo(5);
        assertThat(coach.stats().decisionMaxMicros()).isPositive();
        assertThat(coach.stats().summary()).contains("5 frames decided");
    }

    @Test
    void aPassIsAnnouncedToTheTeam() throws Exception {
        Coach coach = coach(CoordinationMode.SYNCHRONIZED);
        FakeRobot six = robot(coach, 6);
        FakeRobot seven = robot(coach, 7);
        vision.send(Frames.frame().ball(0, 0).robot(6, -0.045, -0.022).robot(7, 0.6, 0.3).robot(11, -1.0, 0.6).tag(1));
        await().atMost(WAIT).until(() -> !seven.instructions().isEmpty());
        CoachInstruction i = seven.instructions().get(0);
        assertThat(i.frameTag()).isEqualTo(1);
        assertThat(i.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.PASS, 7));
        assertThat(i.forRobot(7)).isEqualTo(new PlayerInstruction(7, Strategy.CATCH_PASS, 6));
        assertThat(i.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_ASSIST, 7));
        await().atMost(WAIT).until(() -> !six.instructions().isEmpty());
        assertThat(coach.stats().passesPlanned()).isEqualTo(1);
        assertThat(coach.permits()).extracting(PermitView::role).containsExactly(Strategy.PASS, Strategy.CATCH_PASS);
    }

    @Test
    void sequentialModeInstructsOnEveryFrame() throws Exception {
        Coach coach = coach(CoordinationMode.SEQUENTIAL);
        FakeRobot r = robot(coach, 0);
        assertThat(r.grant().mode()).isEqualTo(CoordinationMode.SEQUENTIAL);
        for (long tag = 1; tag <= 4; tag++) {
            vision.send(Frames.frame().tag(tag));
            long t = tag;
            await().atMost(WAIT).until(() -> r.instructions().stream().anyMatch(i -> i.frameTag() == t));
        }
        assertThat(r.instructions()).allSatisfy(i ->
                assertThat(i.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.SWEEPER, 0)));
        assertThat(coach.stats().instructionsSent()).isGreaterThanOrEqualTo(4);
    }

    @Test
    void closeIsIdempotentAndStatsSurviveIt() {
        Coach coach = coach(CoordinationMode.SYNCHRONIZED);
        coach.close();
        coach.close();
        assertThat(coach.stats().summary()).contains("0 frames decided").contains("permits 0 granted");
    }
}
