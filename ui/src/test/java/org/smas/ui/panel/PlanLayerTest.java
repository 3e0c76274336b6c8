package org.smas.ui.panel;

import org.smas.report.Score;
import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SupportSpot;
import org.smas.sim.ClockMode;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.plan.CoachPlan;

/** The field view draws a snapshot's plan: the pass arrow and the support spot appear, and go with the plan. */
class PlanLayerTest {

    private static WorldSnapshot snapshot(CoachPlan plan) {
        List<RobotView> robots = new ArrayList<>();
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.EAST_LAST; id++) {
            double x = id <= ObjectIds.WEST_LAST ? -0.9 + 0.35 * (id - 6) : 1.2;
            double y = id <= ObjectIds.WEST_LAST ? (id % 2 == 0 ? 0.3 : -0.3) : -0.6 + 0.3 * (id - 11);
            robots.add(new RobotView(id, ObjectIds.sideOf(id), x, y, 0, true, true, 0, 0, false));
        }
        return new WorldSnapshot(new WorldSnapshot.Time(10, 1000, 25, GameState.RUNNING, ClockMode.LOCKSTEP),
                new Score(0, 0), List.of(), new WorldSnapshot.Ball(-0.2, 0.1, 0, 0, 0), robots,
                new WorldSnapshot.Traffic(10, 0), plan);
    }

    /** Pixels painted in {@code c} over the grass (the layer's colours are translucent). */
    private static long pixels(WorldSnapshot s, Color c) {
        FieldView view = new FieldView();
        view.setSize(view.getPreferredSize());
        view.setShowTrails(false);
        view.setFont(new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 12)); // no window to inherit one from
        view.show(s);
        BufferedImage img = new BufferedImage(view.getWidth(), view.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        view.paint(g);
        g.dispose();
        double a = c.getAlpha() / 255.0;
        int r = (int) Math.round(c.getRed() * a + FieldView.GRASS.getRed() * (1 - a));
        int gr = (int) Math.round(c.getGreen() * a + FieldView.GRASS.getGreen() * (1 - a));
        int b = (int) Math.round(c.getBlue() * a + FieldView.GRASS.getBlue() * (1 - a));
        long n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int p = img.getRGB(x, y);
                if (Math.abs(((p >> 16) & 0xff) - r) <= 3 && Math.abs(((p >> 8) & 0xff) - gr) <= 3
                        && Math.abs((p & 0xff) - b) <= 3) {
                    n++;
                }
            }
        }
        return n;
    }

    @Test
    void thePassArrowAndTheSupportSpotAreDrawnWhileOrdered() {
        CoachPlan plan = new CoachPlan(new CoachPlan.PlannedPass(6, 9, 40), List.of(new SupportSpot(8, 0.6, -0.4)));
        assertThat(pixels(snapshot(plan), PlanLayer.PASS)).isGreaterThan(100);
        assertThat(pixels(snapshot(plan), PlanLayer.SPOT)).isGreaterThan(30);
        assertThat(pixels(snapshot(CoachPlan.NONE), PlanLayer.PASS)).isZero();
        assertThat(pixels(snapshot(CoachPlan.NONE), PlanLayer.SPOT)).isZero();
    }
}
