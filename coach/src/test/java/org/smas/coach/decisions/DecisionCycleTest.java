package org.smas.coach.decisions;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.smas.coach.CoachConfig;
import org.smas.coach.Frames;
import org.smas.coach.formation.Formation;
import org.smas.coach.passes.PassPlanner;
import org.smas.coach.roles.GoalieSwap;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.GameState;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Strategy;
import org.smas.protocol.TeamStrategy;
import org.smas.protocol.VisionFrame;

class DecisionCycleTest {

    private static final IntPredicate ALL = id -> true;

    /** Carrier 6 on the ball, 7 free ahead, goalie 10 at home, an opponent far behind. */
    private static Frames passSituation() {
        return Frames.frame().ball(0, 0).robot(6, -0.045, -0.022).robot(7, 0.6, 0.3).robot(10, -1.3, 0)
                .robot(11, -1.0, 0.6);
    }

    @Test
    void plannedPassInstructsPasserReceiverAndTeam() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
        Decision d = cycle.onFrame(passSituation().tag(1), ALL);
        assertThat(d.pass()).isEqualTo(new PassPlanner.PassPlan(6, 7));
        assertThat(d.players()).containsExactly(
                new PlayerInstruction(6, Strategy.PASS, 7),
                new PlayerInstruction(7, Strategy.CATCH_PASS, 6));
        assertThat(d.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_ASSIST, 7));
        assertThat(cycle.passesPlanned()).isEqualTo(1);
    }

    @Test
    void noSecondPassWhileOneIsOnAndRolesReturnWhenReceived() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
        cycle.onFrame(passSituation().tag(1), ALL);
        for (int t = 2; t <= 30; t++) {
            Decision d = cycle.onFrame(passSituation().tag(t), ALL);
            assertThat(d.pass()).isNull();
        }
        assertThat(cycle.passesPlanned()).isEqualTo(1);
        // the ball reaches the receiver
        Decision done = cycle.onFrame(Frames.frame().ball(0.58, 0.3).robot(6, -0.045, -0.022).robot(7, 0.6, 0.3)
                .robot(10, -1.3, 0).robot(11, -1.0, 0.6).tag(31), ALL);
        assertThat(done.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.SWEEPER, 0));
        assertThat(done.forRobot(7)).isEqualTo(new PlayerInstruction(7, Strategy.OFFSIDE, 0));
        assertThat(done.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_NONE, 0));
        assertThat(cycle.passesEnded()).isEqualTo(1);
        // the ball jumped to the receiver between two frames: no frame showed it rolling, so no kick was seen
        assertThat(cycle.passEnds()).containsEntry("met_unkicked", 1L).containsEntry("received", 0L);
    }

    @Test
    void passIsGivenUpAfterTheTimeoutAndTheCoolDownKeepsThePlannerQuiet() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().passTimeoutFrames(10)
                .passCooldownFrames(5).build());
        List<Integer> planned = new ArrayList<>();
        List<Integer> ended = new ArrayList<>();
        long endedBefore = 0;
        for (int n = 0; n < 40; n++) {
            Decision d = cycle.onFrame(passSituation().tag(n + 1), ALL);
            if (d.pass() != null) {
                planned.add(n);
            }
            if (cycle.passesEnded() > endedBefore) {
                ended.add(n);
                endedBefore = cycle.passesEnded();
                assertThat(d.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.SWEEPER, 0));
            }
        }
        // planned on 0, ended on 10, quiet until 15, planned again on 15, ended 25, planned 30, ended ...
        assertThat(planned).containsExactly(0, 15, 30);
        assertThat(cycle.passEnds()).containsEntry("timed_out", (long) ended.size());
        assertThat(ended).containsExactly(10, 25);
    }

    @Test
    void refreshResendsRolesOnFrame2AndEvery9FramesToPlayersWithoutFreshInstructions() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
        List<Integer> refreshed = new ArrayList<>();
        for (int n = 0; n < 30; n++) {
            Decision d = cycle.onFrame(Frames.frame().tag(n + 1), id -> id == 8);
            if (!d.isEmpty()) {
                assertThat(d.players()).containsExactly(new PlayerInstruction(8, Strategy.DRIVE_BALL, 0));
                refreshed.add(n);
            }
        }
        assertThat(refreshed).containsExactly(2, 11, 20, 29);
    }

    @Test
    void freshlyInstructedPlayersAreNotRefreshed() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
        Decision first = cycle.onFrame(passSituation().tag(1), ALL);  // 6 and 7 instructed on frame 0
        assertThat(first.pass()).isNotNull();
        cycle.onFrame(passSituation().tag(2), ALL);
        Decision refresh = cycle.onFrame(passSituation().tag(3), ALL); // frame 2
        assertThat(refresh.players()).extracting(PlayerInstruction::robotId).containsExactly(8, 9, 10);
        // a refresh re-sends the current instruction, the team strategy of the pass included
        assertThat(refresh.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_ASSIST, 7));
    }

    @Test
    void sequentialModeInstructsEveryPermittedPlayerOnEveryFrame() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().mode(CoordinationMode.SEQUENTIAL).build());
        IntPredicate permitted = id -> id != 9;
        for (int n = 0; n < 12; n++) {
            Decision d = cycle.onFrame(passSituation().tag(n + 1), permitted);
            assertThat(d.players()).extracting(PlayerInstruction::robotId).containsExactly(6, 7, 8, 10);
            assertThat(d.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.PASS, 7));
            assertThat(d.forRobot(8)).isEqualTo(new PlayerInstruction(8, Strategy.DRIVE_BALL, 0));
            assertThat(d.forRobot(10)).isEqualTo(new PlayerInstruction(10, Strategy.GOALIE, 0));
            assertThat(d.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_ASSIST, 7));
        }
    }

    @Test
    void noPatternsWhileTheGameIsNotRunning() {
        // the design's swap: the goalie is a step from its goal, so the safe rule would keep it there
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().hysteresisRadii(0)
                .swapRule(GoalieSwap.Rule.DESIGN).build());
        VisionFrame waiting = passSituation().robot(8, -1.35, 0).state(GameState.WAITING).tag(1);
        Decision d = cycle.onFrame(waiting, ALL);
        assertThat(d.pass()).isNull();
        assertThat(d.swap()).isNull();
        assertThat(d.isEmpty()).isTrue();
        // once running, robot 8 nearer the goal than goalie 10 takes over and the pass is planned
        Decision running = cycle.onFrame(passSituation().robot(8, -1.35, 0).tag(2), ALL);
        assertThat(running.swap()).isEqualTo(new GoalieSwap.Swap(8, 10, Strategy.DRIVE_BALL, 0));
        assertThat(running.pass()).isEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    @Test
    void welcomedRobotHearsItsRoleOnTheNextFrame() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
        assertThat(cycle.onFrame(Frames.frame().tag(1), ALL).isEmpty()).isTrue();
        cycle.welcome(9);
        Decision d = cycle.onFrame(Frames.frame().tag(2), ALL);
        assertThat(d.players()).containsExactly(new PlayerInstruction(9, Strategy.FORWARD, 0));
        assertThat(d.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_NONE, 0));
    }

    /**
     * Players 1 and 4 start as the formation says: sweeper and forward by default, sweeper and center under the
     * sweeper formation, the design's backup and center under the design formation.
     */
    @Test
    void players1And4StartAsTheFormationsRolesAndKeepThemAcrossANewGame() {
        for (Formation f : Formation.values()) {
            DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().formation(f).build());
            cycle.welcome(6);
            cycle.welcome(9);
            Decision d = cycle.onFrame(Frames.frame().tag(1), ALL);
            int player1 = f == Formation.DESIGN ? Strategy.BACKUP : Strategy.SWEEPER;
            // the adaptive formation starts as the forward one
            int player4 = f == Formation.FORWARD || f == Formation.ADAPTIVE ? Strategy.FORWARD : Strategy.CENTER;
            assertThat(d.forRobot(6)).isEqualTo(new PlayerInstruction(6, player1, 0));
            assertThat(d.forRobot(9)).isEqualTo(new PlayerInstruction(9, player4, 0));
            assertThat(cycle.roles().role(6)).isEqualTo(player1);
            assertThat(cycle.roles().role(7)).isEqualTo(Strategy.OFFSIDE);
            assertThat(cycle.roles().role(8)).isEqualTo(Strategy.DRIVE_BALL);
            cycle.roles().swap(6, 10);
            cycle.roles().reset();
            assertThat(cycle.roles().role(6)).isEqualTo(player1);
            assertThat(cycle.roles().role(9)).isEqualTo(player4);
            assertThat(cycle.roles().goalie()).isEqualTo(10);
        }
    }

    @Test
    void aPassNotYetKickedEndsWhenAnOpponentGetsNearerTheBall() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
        cycle.onFrame(passSituation().tag(1), ALL);
        cycle.onFrame(passSituation().robot(12, 0.03, 0.0).tag(2), ALL);
        assertThat(cycle.passesEnded()).isEqualTo(1);
        assertThat(cycle.passEnds()).containsEntry("control_lost", 1L);
        assertThat(cycle.passEnds().values().stream().mapToLong(Long::longValue).sum()).isEqualTo(1);
    }

    @Test
    void passEndsWhenAParticipantLosesItsPermit() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
        cycle.onFrame(passSituation().tag(1), ALL);
        Decision d = cycle.onFrame(passSituation().tag(2), id -> id != 7);
        assertThat(cycle.passesEnded()).isEqualTo(1);
        assertThat(cycle.passEnds()).containsEntry("permit_lost", 1L);
        assertThat(d.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.SWEEPER, 0));
        assertThat(d.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_NONE, 0));
    }

    /**
     * Under the default (safe) rule a goalie in its goal keeps it, even with a teammate nearer the goal centre; when
     * its permit lapses (its robot process went away) the nearest permitted teammate takes the goal at once.
     */
    @Test
    void aGoalieThatLosesItsPermitIsReplacedByTheNearestTeammate() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
        Frames frame = Frames.frame().ball(0.3, 0.2).robot(10, -1.25, 0.2).robot(6, -1.2, 0).robot(7, 0.3, 0.3)
                .robot(8, 0.1, -0.2).robot(9, 0.5, 0);
        assertThat(cycle.onFrame(frame.tag(1), ALL).swap()).isNull();
        Decision d = cycle.onFrame(frame.tag(2), id -> id != 10);
        assertThat(d.swap()).isEqualTo(new GoalieSwap.Swap(6, 10, Strategy.SWEEPER, 0));
        assertThat(d.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.GOALIE, 0));
        assertThat(cycle.roles().goalie()).isEqualTo(6);
        assertThat(cycle.roles().role(10)).isEqualTo(Strategy.SWEEPER);
    }

    @Test
    void aGameThatGoesBackToWaitingStartsOverWithoutThePassItsCoolDownOrAnySwap() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().passCooldownFrames(50).hysteresisRadii(0)
                .swapRule(GoalieSwap.Rule.DESIGN).build());
        assertThat(cycle.onFrame(passSituation().tag(1), ALL).pass()).isNotNull();
        // while the pass is on, 8 comes nearer our goal than goalie 10 and takes the goal over
        for (int t = 2; t < 20; t++) {
            cycle.onFrame(Frames.frame().ball(0, 0).robot(6, -0.045, -0.022).robot(7, 0.6, 0.3).robot(8, -1.35, 0)
                    .robot(10, -0.2, 0.6).robot(11, -1.0, 0.6).tag(t), ALL);
        }
        assertThat(cycle.roles().goalie()).isEqualTo(8);

        // the next game is set up: the swap is undone; players hear of it on its first running frame (what the
        // coach says must not depend on how many waiting frames it saw)
        cycle.onFrame(passSituation().state(GameState.WAITING).tag(20), ALL);
        assertThat(cycle.roles().goalie()).isEqualTo(10);
        // that frame plans the pass at once (no cool-down carried over) and tells everyone else its initial role
        Decision first = cycle.onFrame(passSituation().tag(21), ALL);
        assertThat(first.pass()).isEqualTo(new PassPlanner.PassPlan(6, 7));
        assertThat(first.players()).extracting(PlayerInstruction::robotId).containsExactly(6, 7, 8, 9, 10);
        assertThat(first.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.PASS, 7));
        assertThat(first.forRobot(7)).isEqualTo(new PlayerInstruction(7, Strategy.CATCH_PASS, 6));
    }

    @Test
    void aKickedPassIsCalledOffWhenAnOpponentReachesItsLineFirst() {
        // the pass 6 → 7 is planned, then kicked: the ball rolls at 0.5 units/s towards 7
        double ux = 0.6 / Math.hypot(0.6, 0.3), uy = 0.3 / Math.hypot(0.6, 0.3);
        for (boolean blocked : new boolean[] {false, true}) {
            DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().build());
            assertThat(cycle.onFrame(passSituation().tag(1), ALL).pass()).isNotNull();
            for (int t = 2; t <= 6; t++) {
                double s = 0.0125 * (t - 1);
                Frames f = Frames.frame().ball(s * ux, s * uy).robot(6, -0.045, -0.022).robot(7, 0.6, 0.3)
                        .robot(10, -1.3, 0).robot(11, -1.0, 0.6);
                if (blocked) {
                    f.robot(12, 0.3, 0.15); // stands on the line, half way
                }
                cycle.onFrame(f.tag(t), ALL);
            }
            assertThat(cycle.passesEnded()).as("blocked " + blocked).isEqualTo(blocked ? 1 : 0);
            assertThat(cycle.passEnds()).containsEntry("called_off", blocked ? 1L : 0L);
        }
    }
}
