package org.smas.sim.net;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.util.EnumSet;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.smas.protocol.ActionOp;
import org.smas.protocol.CodedAction;
import org.smas.protocol.Heartbeat;
import org.smas.protocol.RobotAction;
import org.smas.sim.play.RobotCommand;
import org.smas.sim.stats.LatencyStats;

class ActionIntakeTest {
    private static final InetSocketAddress FROM = new InetSocketAddress("127.0.0.1", 5555);
    private static final RobotCommand IDLE = RobotCommand.stop(1.0);

    private final AtomicLong clock = new AtomicLong(1_000_000_000L);
    private FrameTimes times;
    private LatencyStats latency;
    private ActionIntake intake;

    @BeforeEach
    void setUp() {
        times = new FrameTimes();
        latency = new LatencyStats();
        // west (6–10) remote, east built in
        intake = new ActionIntake(id -> id <= 10, 250, clock::get, times, latency);
        times.sent(100, 0, true);
    }

    private void send(int id, double steer, double speed, int op) {
        intake.onMessage(new RobotAction(1, id, steer, speed, op, -1), FROM);
    }

    @Test
    void latestValidActionIsAppliedAtTheNextTick() {
        send(7, 0.5, 0.8, ActionOp.MOVE);
        intake.onMessage(new RobotAction(2, 7, 1.5, 0.4, ActionOp.MOVE_AND_KICK, -1), FROM);
        RobotCommand c = intake.next(7, IDLE);
        assertThat(c).isEqualTo(new RobotCommand(1.5, 0.4, true));
        assertThat(intake.applied()).isEqualTo(1);
        assertThat(intake.dropped(DropReason.SUPERSEDED)).isEqualTo(1);
        // the same action again next tick: still in force, not counted twice
        assertThat(intake.next(7, c)).isEqualTo(c);
        assertThat(intake.applied()).isEqualTo(1);
        assertThat(intake.hasAnswered(7, 2)).isTrue();
        assertThat(intake.hasAnswered(7, 3)).isFalse();
    }

    @Test
    void keepsEachRobotsLatestLabelFromTheActionsItApplies() {
        RobotAction move = new RobotAction(1, 7, 0.5, 0.8, ActionOp.MOVE, -1);
        intake.onMessage(move, FROM);
        intake.next(7, IDLE);
        assertThat(intake.displayString(7)).isNull();
        intake.onMessage(move.withDisplayString("marks\t1"), FROM);
        intake.onMessage(new RobotAction(1, 8, 0.5, 0.8, ActionOp.MOVE, -1).withDisplayString("keeper"), FROM);
        assertThat(intake.displayString(7)).as("not before the tick that applies it").isNull();
        intake.next(7, IDLE);
        intake.next(8, IDLE);
        assertThat(intake.displayString(7)).as("cleaned as a hosted robot's").isEqualTo("marks?1");
        assertThat(intake.displayString(8)).isEqualTo("keeper");
        // an action or a short code without a label changes nothing; an empty one clears it
        intake.onMessage(move, FROM);
        intake.next(7, IDLE);
        intake.onMessage(new CodedAction(1, 7, ActionOp.CODE_KEEP), FROM);
        intake.next(7, IDLE);
        assertThat(intake.displayString(7)).isEqualTo("marks?1");
        intake.onMessage(move.withDisplayString(""), FROM);
        intake.next(7, IDLE);
        assertThat(intake.displayString(7)).isEmpty();
        assertThat(intake.displayString(8)).isEqualTo("keeper");
    }

    @Test
    void dropsActionsForRobotsThatAreNotRemoteOrNotRobots() {
        send(12, 0.5, 0.5, ActionOp.MOVE);
        send(5, 0.5, 0.5, ActionOp.MOVE);
        send(99, 0.5, 0.5, ActionOp.MOVE);
        intake.onMessage(new Heartbeat(7, 1), FROM);
        assertThat(intake.dropped(DropReason.NOT_REMOTE)).isEqualTo(1);
        assertThat(intake.dropped(DropReason.UNKNOWN_ROBOT)).isEqualTo(2);
        assertThat(intake.dropped(DropReason.NOT_AN_ACTION)).isEqualTo(1);
        assertThat(intake.next(12, IDLE)).isEqualTo(RobotCommand.stop(IDLE.heading()));
        assertThat(intake.applied()).isZero();
    }

    @Test
    void dropsNonFiniteValuesAndBadCodes() {
        send(6, Double.NaN, 0.5, ActionOp.MOVE);
        send(6, 0.2, Double.POSITIVE_INFINITY, ActionOp.MOVE);
        send(6, 0.2, 0.5, 12);
        intake.onMessage(new CodedAction(1, 6, 7), FROM);
        assertThat(intake.dropped(DropReason.NON_FINITE)).isEqualTo(2);
        assertThat(intake.dropped(DropReason.BAD_CODE)).isEqualTo(2);
        assertThat(intake.droppedFor(6)).isEqualTo(4);
        assertThat(intake.droppedFor(6, DropReason.NON_FINITE)).isEqualTo(2);
        assertThat(intake.droppedFor(6, DropReason.BAD_CODE)).isEqualTo(2);
        assertThat(intake.droppedFor(7, DropReason.BAD_CODE)).isZero();
        assertThat(intake.next(6, IDLE).speed()).isZero();
        assertThat(intake.applied()).isZero();
    }

    @Test
    void onlyAnswersThatLostToANewerOneAreHarmless() {
        assertThat(EnumSet.allOf(DropReason.class).stream().filter(DropReason::harmless))
                .containsExactlyInAnyOrder(DropReason.SUPERSEDED, DropReason.STALE);
    }

    @Test
    void clampsSpeedToZeroOne() {
        send(8, 0.3, 1.7, ActionOp.MOVE);
        assertThat(intake.next(8, IDLE).speed()).isEqualTo(1.0);
        intake.onMessage(new RobotAction(2, 8, 0.3, -0.5, ActionOp.MOVE, -1), FROM);
        assertThat(intake.next(8, IDLE).speed()).isEqualTo(0.0);
        assertThat(intake.clamped()).isEqualTo(2);
    }

    @Test
    void olderFramesAnswersAreStale() {
        intake.onMessage(new RobotAction(10, 9, 0.3, 0.5, ActionOp.MOVE, -1), FROM);
        intake.onMessage(new RobotAction(9, 9, 2.0, 0.5, ActionOp.MOVE, -1), FROM);
        assertThat(intake.dropped(DropReason.STALE)).isEqualTo(1);
        assertThat(intake.next(9, IDLE).heading()).isEqualTo(0.3);
    }

    @Test
    void answersToFramesNeverSentAreDropped() {
        intake.onMessage(new RobotAction(1_000_000, 9, 0.3, 0.5, ActionOp.MOVE, -1), FROM);
        assertThat(intake.dropped(DropReason.UNKNOWN_FRAME)).isEqualTo(1);
        send(9, 0.4, 0.5, ActionOp.MOVE);
        assertThat(intake.next(9, IDLE).heading()).isEqualTo(0.4);
    }

    @Test
    void shortCodesStopKickOrKeep() {
        RobotCommand moving = new RobotCommand(2.0, 0.7, false);
        intake.onMessage(new CodedAction(1, 10, ActionOp.CODE_STOP), FROM);
        assertThat(intake.next(10, moving)).isEqualTo(RobotCommand.stop(2.0));
        intake.onMessage(new CodedAction(2, 10, ActionOp.CODE_KICK), FROM);
        assertThat(intake.next(10, moving)).isEqualTo(new RobotCommand(2.0, 0, true));
        intake.onMessage(new CodedAction(3, 10, ActionOp.CODE_KEEP), FROM);
        assertThat(intake.next(10, moving)).isSameAs(moving);
    }

    @Test
    void failsafeStopsARobotWhoseActionsStopUntilTheyResume() {
        send(7, 0.5, 0.9, ActionOp.MOVE);
        assertThat(intake.next(7, IDLE).speed()).isEqualTo(0.9);
        clock.addAndGet(240_000_000L);
        assertThat(intake.next(7, IDLE).speed()).as("240 ms: still in force").isEqualTo(0.9);
        clock.addAndGet(20_000_000L);
        RobotCommand stopped = intake.next(7, new RobotCommand(0.5, 0.9, false));
        assertThat(stopped.speed()).as("260 ms: failsafe").isZero();
        assertThat(stopped.heading()).isEqualTo(0.5);
        assertThat(intake.inFailsafe(7)).isTrue();
        assertThat(intake.failsafeStops()).isEqualTo(1);
        intake.onMessage(new RobotAction(2, 7, 0.6, 0.8, ActionOp.MOVE, -1), FROM);
        assertThat(intake.next(7, stopped).speed()).isEqualTo(0.8);
        assertThat(intake.inFailsafe(7)).isFalse();
    }

    @Test
    void responseTimeIsMeasuredFromTheAnsweredFramesSendTime() {
        times.sent(42, clock.get(), true);
        clock.addAndGet(12_000_000L);
        intake.onMessage(new RobotAction(42, 6, 0.1, 0.5, ActionOp.MOVE, 9_000), FROM);
        assertThat(latency.count()).isEqualTo(1);
        assertThat(latency.responseMs().max()).isBetween(11.9, 12.1);
        assertThat(latency.decisionMs().max()).isBetween(8.9, 9.1);
        assertThat(latency.networkMs().max()).isBetween(2.9, 3.1);
    }

    @Test
    void answersToFramesBeforeTheKickOffAreNotResponseTimesOfTheMatch() {
        times.sent(42, clock.get(), false);
        clock.addAndGet(150_000_000L);
        intake.onMessage(new RobotAction(42, 6, 0.1, 0.5, ActionOp.MOVE, 9_000), FROM);
        times.sent(43, clock.get(), true);
        clock.addAndGet(1_000_000L);
        intake.onMessage(new RobotAction(43, 6, 0.1, 0.5, ActionOp.MOVE, 9_000), FROM);
        assertThat(latency.count()).isEqualTo(1);
        assertThat(latency.responseMs().max()).isBetween(0.9, 1.1);
        assertThat(intake.lastResponseMicros(6)).isEqualTo(1_000);
    }
}
