package org.smas.rcs;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.RobotAction;
import org.smas.protocol.SeenObject;
import org.smas.protocol.Strategy;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.FuzzyRules;

/** The waiting frames of a real-time match rehearse the running game on a brain of their own (KickOffRehearsal). */
class KickOffRehearsalTest {
    private static final int ROBOT = 7;
    private static final FuzzyRules RULES = FuzzyRules.bundled();

    private final List<RobotAction> sent = new ArrayList<>();

    private CoachedPlayer player(List<RobotAction> to) {
        DecisionStats stats = new DecisionStats();
        CoachedPlayer p = new CoachedPlayer(RULES, new ActionSender(to::add, stats, id -> { }), stats,
                1_000_000_000L, System::nanoTime);
        p.onPermit(ROBOT, CoordinationMode.SYNCHRONIZED);
        return p;
    }

    /** Both teams spread over the centre, the ball just east of the spot. */
    private static VisionFrame frame(long tag, GameState state, boolean lockstep) {
        List<SeenObject> objects = new ArrayList<>();
        objects.add(new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, 0.1, 0.05, 0));
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.EAST_LAST; id++) {
            boolean west = id <= ObjectIds.WEST_LAST;
            int k = id - (west ? ObjectIds.WEST_FIRST : ObjectIds.EAST_FIRST);
            objects.add(new SeenObject(id, ObjectIds.flagOf(id), west ? -0.3 - 0.15 * k : 0.3 + 0.15 * k,
                    0.2 * (k % 3 - 1), west ? 0 : Math.PI));
        }
        return new VisionFrame(tag, 0, 0, objects, tag, -1, state, lockstep);
    }

    private static CoachInstruction goalie() {
        return new CoachInstruction(1, -1, null, List.of(new PlayerInstruction(ROBOT, Strategy.GOALIE, 0)));
    }

    @Test
    void rehearsesTheWaitingFramesOfARealTimeGameOnly() {
        CoachedPlayer p = player(sent);
        for (long tag = 1; tag <= 3; tag++) {
            p.onFrame(frame(tag, GameState.WAITING, false), false);
        }
        p.onFrame(frame(4, GameState.WAITING, true), false);
        p.onFrame(frame(5, GameState.RUNNING, false), false);
        p.onFrame(frame(6, GameState.PAUSED, false), false);
        assertThat(p.rehearsed()).as("the three waiting real-time frames; not lockstep, running or paused ones")
                .isEqualTo(3);
        assertThat(sent).extracting(RobotAction::tag).containsExactly(1L, 2L, 3L, 4L, 5L, 6L);
        assertThat(sent.subList(0, 4)).extracting(RobotAction::speed).as("waiting: the robot stands").containsOnly(0.0);
        assertThat(sent.get(4).speed()).as("running: it plays").isPositive();
    }

    @Test
    void aLongWaitIsRehearsedOnlyForTheKickOffWarmUpsLongestWait() {
        CoachedPlayer p = player(sent);
        long tag = 0;
        for (int i = 0; i < KickOffRehearsal.LIMIT + 50; i++) {
            p.onFrame(frame(++tag, GameState.WAITING, false), false);
        }
        assertThat(p.rehearsed()).isEqualTo(KickOffRehearsal.LIMIT);
        assertThat(sent).as("every waiting frame is answered all the same").hasSize(KickOffRehearsal.LIMIT + 50);
        p.onFrame(frame(++tag, GameState.RUNNING, false), false);
        p.onFrame(frame(++tag, GameState.WAITING, false), false);
        assertThat(p.rehearsed()).as("a new wait (the next situation of a series) is rehearsed again")
                .isEqualTo(KickOffRehearsal.LIMIT + 1);
    }

    @Test
    void theRobotsOwnBrainNeverSeesTheRehearsal() {
        List<RobotAction> rehearsed = new ArrayList<>();
        CoachedPlayer withRehearsal = player(rehearsed);
        withRehearsal.onInstruction(goalie());
        for (long tag = 1; tag <= 40; tag++) {
            withRehearsal.onFrame(frame(tag, GameState.WAITING, false), false);
        }
        List<RobotAction> direct = new ArrayList<>();
        CoachedPlayer without = player(direct);
        without.onInstruction(goalie());
        List<RobotAction> unInstructed = new ArrayList<>();
        CoachedPlayer offside = player(unInstructed);
        for (long tag = 41; tag <= 80; tag++) {
            withRehearsal.onFrame(frame(tag, GameState.RUNNING, false), false);
            without.onFrame(frame(tag, GameState.RUNNING, false), false);
            offside.onFrame(frame(tag, GameState.RUNNING, false), false);
        }
        assertThat(withRehearsal.rehearsed()).isEqualTo(40);
        List<RobotAction> played = rehearsed.subList(40, rehearsed.size());
        assertThat(played).extracting(RobotAction::steer).as("the coach's goalie role held through the rehearsal")
                .containsExactlyElementsOf(direct.stream().map(RobotAction::steer).toList());
        assertThat(played).extracting(RobotAction::speed)
                .containsExactlyElementsOf(direct.stream().map(RobotAction::speed).toList());
        assertThat(unInstructed).extracting(RobotAction::steer).as("its own role (offside) plays otherwise")
                .isNotEqualTo(direct.stream().map(RobotAction::steer).toList());
    }
}
