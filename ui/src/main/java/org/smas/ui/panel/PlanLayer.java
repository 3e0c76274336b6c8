package org.smas.ui.panel;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import org.smas.geom.Field;
import org.smas.protocol.SupportSpot;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.plan.CoachPlan;

/**
 * Draws the coach's plan of a snapshot under the robots: the ordered pass as an arrow from passer to receiver,
 * each support spot as a ring with a thin dashed line from its robot. Stateless; Swing thread.
 */
final class PlanLayer {
    static final Color PASS = new Color(255, 235, 59, 220);
    static final Color SPOT = new Color(0, 229, 255, 200);
    /** From a robot to its spot; strokes are immutable, so one serves every repaint. */
    private static final BasicStroke TO_SPOT = new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10,
            new float[] {3, 3}, 0);

    private PlanLayer() {
    }

    static void draw(Graphics2D g, FieldScale f, WorldSnapshot s) {
        CoachPlan plan = s.plan();
        for (SupportSpot spot : plan.spots()) {
            drawSpot(g, f, s.robot(spot.robotId()), spot);
        }
        for (CoachPlan.PlannedPass pass : plan.passes()) { // one per coach when two coached teams meet
            RobotView from = s.robot(pass.passer());
            RobotView to = s.robot(pass.receiver());
            if (from != null && to != null) {
                drawArrow(g, f, from, to);
            }
        }
    }

    private static void drawSpot(Graphics2D g, FieldScale f, RobotView robot, SupportSpot spot) {
        double x = f.x(spot.x());
        double y = f.y(spot.y());
        double r = f.length(Field.ROBOT_RADIUS) * 0.8;
        if (robot != null) {
            g.setStroke(TO_SPOT);
            g.setColor(SPOT);
            g.draw(new Line2D.Double(f.x(robot.x()), f.y(robot.y()), x, y));
        }
        g.setStroke(new BasicStroke((float) Math.max(1.5, r / 5)));
        g.setColor(SPOT);
        g.draw(new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r));
        g.draw(new Line2D.Double(x - r * 0.5, y, x + r * 0.5, y));
        g.draw(new Line2D.Double(x, y - r * 0.5, x, y + r * 0.5));
    }

    /** From the passer's rim to the receiver's rim, with a head at the receiver. */
    private static void drawArrow(Graphics2D g, FieldScale f, RobotView from, RobotView to) {
        double x0 = f.x(from.x());
        double y0 = f.y(from.y());
        double x1 = f.x(to.x());
        double y1 = f.y(to.y());
        double len = Math.hypot(x1 - x0, y1 - y0);
        double rim = f.length(Field.ROBOT_RADIUS) * 1.2;
        if (len <= 2 * rim) {
            return;
        }
        double ux = (x1 - x0) / len;
        double uy = (y1 - y0) / len;
        double sx = x0 + ux * rim;
        double sy = y0 + uy * rim;
        double ex = x1 - ux * rim;
        double ey = y1 - uy * rim;
        float width = (float) Math.max(2, f.length(0.01));
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(PASS);
        double head = Math.max(8, width * 4);
        g.draw(new Line2D.Double(sx, sy, ex - ux * head * 0.6, ey - uy * head * 0.6));
        Path2D tip = new Path2D.Double();
        tip.moveTo(ex, ey);
        tip.lineTo(ex - ux * head - uy * head * 0.5, ey - uy * head + ux * head * 0.5);
        tip.lineTo(ex - ux * head + uy * head * 0.5, ey - uy * head - ux * head * 0.5);
        tip.closePath();
        g.fill(tip);
    }
}
