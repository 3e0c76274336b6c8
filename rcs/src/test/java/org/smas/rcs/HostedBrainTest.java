package org.smas.rcs;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.GameState;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.rcs.hosted.HostedRobots;

/** A robot played by a hosted team's brain ({@code smas rcs --brain teambots:CLASS}) inside the RCS's decider. */
class HostedBrainTest {
    private final List<RobotAction> sent = new ArrayList<>();
    private final List<Integer> hostedFor = new ArrayList<>();
    private final AtomicInteger steps = new AtomicInteger();
    private final AtomicInteger finished = new AtomicInteger();
    private final AtomicInteger ended = new AtomicInteger();
    /** The label the team shows as of its last step ({@code null}: none set yet, as TeamBots' "blank"). */
    private String label;
    /** Steps 1, 2, 4, … turn to 1.0 rad; step 3 throws (the host answers null): the previous command stands. */
    private final HostedRobots team = new HostedRobots() {
        @Override
        public Command decide(int robotId, VisionFrame frame) {
            int n = steps.incrementAndGet();
            return n == 3 ? null : new Command(1.0, 0.1 * n, n == 2);
        }

        @Override
        public String displayString(int robotId) {
            return label;
        }

        @Override
        public void finish() {
            finished.incrementAndGet();
        }
    };

    private RobotDecider decider() {
        RobotDecider d = new RobotDecider(FuzzyRules.bundled(), sent::add, new DecisionStats(), 1_000_000_000L,
                id -> ended.incrementAndGet(), System::nanoTime);
        d.hostBrain(id -> {
            hostedFor.add(id);
            return team;
        });
        return d;
    }

    private static VisionFrame frame(long tag, GameState state) {
        return new VisionFrame(tag, 0, 0, List.of(), tag, -1, state, true);
    }

    @Test
    void stepsOnEveryRunningFrameAtOnceWithoutTheCoachsAnswer() {
        RobotDecider d = decider();
        d.onPermit(12, CoordinationMode.SYNCHRONIZED);
        d.onCoachConnected(true);
        d.onFrame(frame(2, GameState.RUNNING), false);
        d.onInstruction(new CoachInstruction(0, 2, null, List.of(), List.of()));
        d.onFrame(frame(3, GameState.RUNNING), false);
        d.onFrame(frame(4, GameState.RUNNING), false);
        assertThat(d.waiting()).isFalse();
        assertThat(sent).extracting(RobotAction::tag).containsExactly(2L, 3L, 4L);
        assertThat(sent).extracting(RobotAction::robotId).containsOnly(12);
        assertThat(sent.get(1).speed()).isEqualTo(0.2);
        assertThat(sent.get(2).speed()).as("the step that failed keeps the previous command").isEqualTo(0.2);
        assertThat(hostedFor).containsExactly(12);
    }

    /** A real-time simulator kicks off once every robot has answered a second of waiting frames (KickOffWarmUp). */
    @Test
    void framesOfAGameThatIsNotRunningAreAnsweredStandingWithoutAStep() {
        RobotDecider d = decider();
        d.onFrame(frame(1, GameState.WAITING), false);
        assertThat(sent).as("no permit, no robot to answer for").isEmpty();
        d.onPermit(12, CoordinationMode.SYNCHRONIZED);
        d.onFrame(frame(2, GameState.WAITING), false);
        d.onFrame(frame(3, GameState.WAITING), false);
        assertThat(steps).as("a waiting game is not stepped").hasValue(0);
        assertThat(sent).extracting(RobotAction::tag).containsExactly(2L, 3L);
        assertThat(sent).extracting(RobotAction::speed).containsOnly(0.0);
        assertThat(sent).extracting(RobotAction::kick).containsOnly(false);
        d.onFrame(frame(4, GameState.RUNNING), false);
        d.onFrame(frame(5, GameState.PAUSED), false);
        assertThat(steps).as("only the running frame is stepped").hasValue(1);
        assertThat(sent).extracting(RobotAction::tag).containsExactly(2L, 3L, 4L, 5L);
        assertThat(sent.get(2).speed()).isEqualTo(0.1);
        assertThat(sent.get(3).speed()).as("paused: standing").isEqualTo(0.0);
        assertThat(sent.get(3).steer()).as("where it faced").isEqualTo(sent.get(2).steer());
    }

    @Test
    void theFinalWhistleSendsTheLastCommandAndEndsTheTeamOnce() {
        RobotDecider d = decider();
        d.onPermit(7, CoordinationMode.SYNCHRONIZED);
        d.onPermit(7, CoordinationMode.SYNCHRONIZED); // a reconnect keeps the robot and its team
        d.onFrame(frame(1, GameState.RUNNING), false);
        d.onFrame(frame(2, GameState.ENDED), false);
        d.onFrame(frame(3, GameState.ENDED), false);
        assertThat(steps).hasValue(1);
        assertThat(finished).hasValue(1);
        assertThat(ended).hasValue(1);
        assertThat(sent).extracting(RobotAction::speed).containsExactly(0.1, 0.1, 0.1);
        assertThat(hostedFor).containsExactly(7);
    }

    @Test
    void everyActionCarriesTheLabelOnceTheRobotHasShownOne() {
        RobotDecider d = decider();
        d.onPermit(9, CoordinationMode.SYNCHRONIZED);
        d.onFrame(frame(1, GameState.RUNNING), false);
        label = "ball";
        d.onFrame(frame(2, GameState.RUNNING), false);
        d.onFrame(frame(3, GameState.RUNNING), false);
        label = null;
        d.onFrame(frame(4, GameState.RUNNING), false);
        d.onFrame(frame(5, GameState.ENDED), false);
        assertThat(sent).extracting(RobotAction::displayString).as("none, then the label while it stands, then none")
                .containsExactly(null, "ball", "ball", "", "");
    }
}
