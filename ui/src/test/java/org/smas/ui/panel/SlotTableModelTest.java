package org.smas.ui.panel;

import org.smas.report.Score;
import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.smas.coach.permits.PermitView;
import org.smas.protocol.ActionOp;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.RobotAction;
import org.smas.protocol.Side;
import org.smas.protocol.Strategy;
import org.smas.sim.ClockMode;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.net.ActionIntake;
import org.smas.sim.net.FrameTimes;
import org.smas.sim.stats.LatencyStats;

/** The side panel's team slots: permits from the coach, answers and response times from the simulator. */
class SlotTableModelTest {
    private static final InetSocketAddress FROM = new InetSocketAddress("127.0.0.1", 5000);

    @Test
    void listsTheFiveSlotsWithWhoHoldsThemAndHowTheyAnswer() {
        AtomicLong now = new AtomicLong(1_000_000_000L);
        FrameTimes frames = new FrameTimes();
        ActionIntake intake = new ActionIntake(id -> id <= 10, 250, now::get, frames, new LatencyStats());
        SlotTableModel model = new SlotTableModel(Side.WEST);
        assertThat(model.getRowCount()).isEqualTo(5);
        assertThat(model.connected()).isZero();

        frames.sent(41, now.get(), true);
        now.addAndGet(3_500_000); // answered 3.5 ms after the frame went out
        intake.onMessage(new RobotAction(41, 7, 0.5, 1.0, ActionOp.MOVE, 800), FROM);
        List<PermitView> permits = List.of(
                new PermitView(6, true, "127.0.0.1:40100", "a", Strategy.GOALIE, 3, Instant.EPOCH),
                new PermitView(7, true, "127.0.0.1:40101", null, Strategy.PASS, 4, Instant.EPOCH),
                new PermitView(9, false, "127.0.0.1:40103", null, Strategy.CENTER, 1, Instant.EPOCH));
        model.update(permits, null, intake);

        assertThat(model.connected()).isEqualTo(2);
        assertThat(model.getValueAt(0, 0)).isEqualTo(6L);
        assertThat(model.getValueAt(0, 1)).isEqualTo("connected");
        assertThat(model.getValueAt(0, 2)).isEqualTo("127.0.0.1:40100");
        assertThat(model.getValueAt(0, 3)).isEqualTo("goalie");
        assertThat(model.getValueAt(0, 4)).isEqualTo(0L);
        assertThat(model.getValueAt(0, 5)).isEqualTo("");
        assertThat(model.getValueAt(1, 3)).isEqualTo("pass");
        assertThat(model.getValueAt(1, 4)).isEqualTo(1L);
        assertThat(model.getValueAt(1, 5)).isEqualTo("3.5 ms");
        assertThat(model.getValueAt(2, 1)).isEqualTo("—");
        assertThat(model.getValueAt(3, 1)).isEqualTo("reconnecting");
        assertThat(model.slot(4).robotId()).isEqualTo(10);

        model.update(List.of(), null, intake); // the coach stopped
        assertThat(model.connected()).isZero();
    }

    @Test
    void robotsCoachedFromAnotherProcessShowAsOnVision() {
        ActionIntake intake = new ActionIntake(id -> id <= 10, 250, () -> 0L, new FrameTimes(), new LatencyStats());
        List<RobotView> robots = new ArrayList<>();
        for (int id = 6; id <= 15; id++) {
            robots.add(new RobotView(id, ObjectIds.sideOf(id), 0, 0, 0, id <= 10, id == 7 || id == 8, 0, 0, false));
        }
        WorldSnapshot s = new WorldSnapshot(new WorldSnapshot.Time(0, 100, 25, GameState.WAITING, ClockMode.REALTIME),
                new Score(0, 0), List.of(), new WorldSnapshot.Ball(0, 0, 0, 0, 0), robots, WorldSnapshot.Traffic.NONE, null);
        SlotTableModel model = new SlotTableModel(Side.WEST);
        model.update(List.of(), s, intake);
        assertThat(model.connected()).isZero();
        assertThat(model.subscribed()).isEqualTo(2);
        assertThat(model.getValueAt(1, 1)).isEqualTo("on vision (other coach)");
        assertThat(model.getValueAt(0, 1)).isEqualTo("—");
    }

    /**
     * Answers that only lost to a newer answer (all but the last before kick-off, overtaken ones) are harmless:
     * they stay out of the Refused column, which counts only what a user should look at.
     */
    @Test
    void harmlessDropsStayOutOfTheRefusedColumn() {
        FrameTimes frames = new FrameTimes();
        ActionIntake intake = new ActionIntake(id -> id <= 10, 250, () -> 0L, frames, new LatencyStats());
        frames.sent(40, 0, true);
        frames.sent(41, 0, true);
        for (int i = 0; i < 372; i++) { // before kick-off no tick applies an answer: each newer one replaces it
            intake.onMessage(new RobotAction(41, 7, 0.5, 1.0, ActionOp.MOVE, 800), FROM);
        }
        intake.onMessage(new RobotAction(41, 6, 0.5, 1.0, ActionOp.MOVE, 800), FROM);
        intake.onMessage(new RobotAction(40, 6, 0.5, 1.0, ActionOp.MOVE, 800), FROM); // overtaken: stale
        intake.onMessage(new RobotAction(41, 6, Double.NaN, 1.0, ActionOp.MOVE, 800), FROM);
        intake.onMessage(new RobotAction(99, 6, 0.5, 1.0, ActionOp.MOVE, 800), FROM); // a frame never sent
        SlotTableModel model = new SlotTableModel(Side.WEST);
        model.update(List.of(), null, intake);

        assertThat(SlotTableModel.COLUMNS[SlotTableModel.REFUSED]).isEqualTo("Refused");
        assertThat(SlotTableModel.COLUMNS[SlotTableModel.SUPERSEDED]).isEqualTo("Superseded");
        assertThat(model.getValueAt(1, SlotTableModel.REFUSED)).as("robot 7 refused").isEqualTo(0L);
        assertThat(model.getValueAt(1, SlotTableModel.SUPERSEDED)).as("robot 7 superseded").isEqualTo(371L);
        assertThat(model.dropDetail(1, SlotTableModel.REFUSED)).isEqualTo("<html>no action refused</html>");
        assertThat(model.dropDetail(1, SlotTableModel.SUPERSEDED)).contains("superseded: 371", "stale: 0");

        assertThat(model.getValueAt(0, SlotTableModel.REFUSED)).as("robot 6 refused").isEqualTo(2L);
        assertThat(model.getValueAt(0, SlotTableModel.SUPERSEDED)).as("robot 6 stale").isEqualTo(1L);
        assertThat(model.dropDetail(0, SlotTableModel.REFUSED))
                .contains("non_finite: 1", "unknown_frame: 1").doesNotContain("stale", "superseded");
        assertThat(model.getValueAt(2, SlotTableModel.REFUSED)).isEqualTo(0L);
        assertThat(model.getValueAt(2, SlotTableModel.SUPERSEDED)).isEqualTo(0L);
    }
}
