package org.smas.ui.panel;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.util.Locale;
import javax.swing.JComponent;
import org.smas.geom.Field;
import org.smas.protocol.GameState;
import org.smas.protocol.Side;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.world.CornerCircles;

/**
 * The field to scale with its goals and rounded corners, the robots (team colour, id, heading, the label their team
 * shows under them), the ball,
 * the coach's plan ({@link PlanLayer}: pass order, support spots) and, optionally, the trails. Paints the last snapshot it was given; Swing thread only.
 */
final class FieldView extends JComponent {
    static final Color GRASS = new Color(0x2e7d32);
    static final Color OUTSIDE = new Color(0x1b4d1f);
    static final Color LINES = new Color(255, 255, 255, 200);
    static final Color WEST = new Color(0x1e63d6);
    static final Color EAST = new Color(0xd8352a);
    static final Color BALL = new Color(0xff9800);
    /** Behind a robot's display string: dark enough to read on grass and on a robot. */
    static final Color LABEL_TAG = new Color(0, 0, 0, 150);

    private WorldSnapshot snapshot;
    private final Trails trails = new Trails();
    private boolean showTrails = true;
    private int highlighted;

    FieldView() {
        setPreferredSize(new Dimension((int) Math.round((Field.LENGTH + 2 * Field.GOAL_DEPTH) * Field.PIXELS_PER_UNIT)
                + 2 * FieldScale.PADDING, (int) Math.round(Field.WIDTH * Field.PIXELS_PER_UNIT) + 2 * FieldScale.PADDING));
        setOpaque(true);
    }

    /** Shows a new snapshot (repaints when it changed). */
    void show(WorldSnapshot s) {
        if (s == snapshot) {
            return;
        }
        snapshot = s;
        trails.sample(s);
        repaint();
    }

    /** Adds a snapshot to the trails without drawing it: the ticks a replay passes between two frames drawn. */
    void trail(WorldSnapshot s) {
        trails.sample(s);
    }

    /** Forgets the trails (a replay jumped). */
    void clearTrails() {
        trails.clear();
        repaint();
    }

    /** Trail samples held for a body (0 = ball, 1.. = robots in snapshot order). */
    int trailSamples(int body) {
        return trails.size(body);
    }

    /** The snapshot drawn last. */
    WorldSnapshot shown() {
        return snapshot;
    }

    void setShowTrails(boolean on) {
        showTrails = on;
        repaint();
    }

    boolean showsTrails() {
        return showTrails;
    }

    /** A robot drawn with a ring (the one the fuzzy view follows), 0 for none. */
    void setHighlighted(int robotId) {
        highlighted = robotId;
        repaint();
    }

    FieldScale scale() {
        return FieldScale.fit(getWidth(), getHeight());
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            g.setColor(OUTSIDE);
            g.fillRect(0, 0, getWidth(), getHeight());
            FieldScale f = scale();
            drawField(g, f);
            WorldSnapshot s = snapshot;
            if (s == null) {
                return;
            }
            if (showTrails) {
                drawTrails(g, f, s);
            }
            PlanLayer.draw(g, f, s);
            for (RobotView r : s.robots()) {
                drawRobot(g, f, r);
            }
            drawBall(g, f, s.ball().x(), s.ball().y());
            for (RobotView r : s.robots()) {
                drawDisplayString(g, f, r); // over every body, so a neighbour never hides a label
            }
            drawState(g, f, s.time().state());
            drawZoom(g, f);
        } finally {
            g.dispose();
        }
    }

    private void drawField(Graphics2D g, FieldScale f) {
        double hl = Field.HALF_LENGTH;
        double hw = Field.HALF_WIDTH;
        Rectangle2D pitch = new Rectangle2D.Double(f.x(-hl), f.y(hw), f.length(Field.LENGTH), f.length(Field.WIDTH));
        g.setColor(GRASS);
        g.fill(pitch);
        float line = (float) Math.max(1.5, f.length(0.008));
        g.setStroke(new BasicStroke(line));
        g.setColor(LINES);
        g.draw(pitch);
        g.draw(new Line2D.Double(f.x(0), f.y(hw), f.x(0), f.y(-hw)));
        double r = 0.25;
        g.draw(new Ellipse2D.Double(f.x(-r), f.y(r), f.length(2 * r), f.length(2 * r)));
        drawCorners(g, f);
        drawGoal(g, f, -1, WEST);
        drawGoal(g, f, +1, EAST);
    }

    /** The corner circles keep the ball out of the corners: the part inside the field is shaded. */
    private void drawCorners(Graphics2D g, FieldScale f) {
        Rectangle2D pitch = new Rectangle2D.Double(f.x(-Field.HALF_LENGTH), f.y(Field.HALF_WIDTH),
                f.length(Field.LENGTH), f.length(Field.WIDTH));
        java.awt.Shape old = g.getClip();
        g.clip(pitch);
        g.setColor(new Color(0, 0, 0, 60));
        double rr = CornerCircles.RADIUS;
        for (int sx = -1; sx <= 1; sx += 2) {
            for (int sy = -1; sy <= 1; sy += 2) {
                double cx = sx * CornerCircles.CENTRE_X;
                double cy = sy * CornerCircles.CENTRE_Y;
                g.fill(new Ellipse2D.Double(f.x(cx - rr), f.y(cy + rr), f.length(2 * rr), f.length(2 * rr)));
            }
        }
        g.setClip(old);
    }

    private void drawGoal(Graphics2D g, FieldScale f, int sign, Color team) {
        double mouth = sign * Field.HALF_LENGTH;
        double back = sign * (Field.HALF_LENGTH + Field.GOAL_DEPTH);
        double gw = Field.GOAL_HALF_WIDTH;
        Rectangle2D box = new Rectangle2D.Double(f.x(Math.min(mouth, back)), f.y(gw), f.length(Field.GOAL_DEPTH),
                f.length(2 * gw));
        g.setColor(new Color(team.getRed(), team.getGreen(), team.getBlue(), 90));
        g.fill(box);
        g.setColor(Color.WHITE);
        g.draw(box);
    }

    private void drawTrails(Graphics2D g, FieldScale f, WorldSnapshot s) {
        g.setStroke(new BasicStroke((float) Math.max(1, f.length(0.006)), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        Path2D ball = trails.path(0, f);
        if (ball != null) {
            g.setColor(new Color(255, 200, 80, 160));
            g.draw(ball);
        }
        for (int i = 0; i < s.robots().size(); i++) {
            Path2D p = trails.path(i + 1, f);
            if (p != null) {
                Color c = s.robots().get(i).side() == Side.WEST ? WEST : EAST;
                g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 110));
                g.draw(p);
            }
        }
    }

    private void drawRobot(Graphics2D g, FieldScale f, RobotView r) {
        double rad = f.length(Field.ROBOT_RADIUS);
        double cx = f.x(r.x());
        double cy = f.y(r.y());
        Color team = r.side() == Side.WEST ? WEST : EAST;
        Ellipse2D body = new Ellipse2D.Double(cx - rad, cy - rad, 2 * rad, 2 * rad);
        g.setColor(team);
        g.fill(body);
        g.setStroke(new BasicStroke((float) Math.max(1.2, rad / 8)));
        g.setColor(r.failsafe() ? Color.YELLOW : Color.WHITE);
        g.draw(body);
        // heading: a line from the centre past the rim, in screen coordinates (y flipped)
        double hx = Math.cos(r.heading());
        double hy = -Math.sin(r.heading());
        g.setStroke(new BasicStroke((float) Math.max(2, rad / 5), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(Color.WHITE);
        g.draw(new Line2D.Double(cx + hx * rad * 0.55, cy + hy * rad * 0.55, cx + hx * rad * 1.45, cy + hy * rad * 1.45));
        if (r.id() == highlighted) {
            g.setStroke(new BasicStroke((float) Math.max(1.5, rad / 6), BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER,
                    10, new float[] {4, 3}, 0));
            g.setColor(Color.YELLOW);
            g.draw(new Ellipse2D.Double(cx - rad * 1.7, cy - rad * 1.7, rad * 3.4, rad * 3.4));
        }
        g.setFont(getFont().deriveFont(Font.BOLD, (float) Math.max(9, rad * 0.95)));
        FontMetrics fm = g.getFontMetrics();
        String id = Integer.toString(r.id());
        g.setColor(Color.WHITE);
        g.drawString(id, (float) (cx - fm.stringWidth(id) / 2.0), (float) (cy + (fm.getAscent() - fm.getDescent()) / 2.0));
    }

    /** The label the robot's team shows (TeamBots' setDisplayString) under it, on a dark tag; none when empty. */
    private void drawDisplayString(Graphics2D g, FieldScale f, RobotView r) {
        String label = r.displayString();
        if (label.isEmpty()) {
            return;
        }
        double rad = f.length(Field.ROBOT_RADIUS);
        g.setFont(getFont().deriveFont(Font.PLAIN, (float) Math.max(9, rad * 0.8)));
        FontMetrics fm = g.getFontMetrics();
        double w = fm.stringWidth(label) + 6;
        double h = fm.getAscent() + fm.getDescent() + 2;
        double left = f.x(r.x()) - w / 2;
        double top = f.y(r.y()) + rad * 1.25;
        g.setColor(LABEL_TAG);
        g.fill(new java.awt.geom.RoundRectangle2D.Double(left, top, w, h, 6, 6));
        g.setColor(Color.WHITE);
        g.drawString(label, (float) (left + 3), (float) (top + 1 + fm.getAscent()));
    }

    private void drawBall(Graphics2D g, FieldScale f, double x, double y) {
        double rad = Math.max(3, f.length(Field.BALL_RADIUS));
        Ellipse2D ball = new Ellipse2D.Double(f.x(x) - rad, f.y(y) - rad, 2 * rad, 2 * rad);
        g.setColor(BALL);
        g.fill(ball);
        g.setStroke(new BasicStroke(1.2f));
        g.setColor(Color.BLACK);
        g.draw(ball);
    }

    /** A large word over the field while the game does not run. */
    private void drawState(Graphics2D g, FieldScale f, GameState st) {
        String word = switch (st) {
            case WAITING -> "WAITING";
            case PAUSED -> "PAUSED";
            case ENDED -> "ENDED";
            default -> null;
        };
        if (word == null) {
            return;
        }
        g.setFont(getFont().deriveFont(Font.BOLD, (float) Math.max(14, f.length(0.12))));
        FontMetrics fm = g.getFontMetrics();
        g.setColor(new Color(255, 255, 255, 150));
        g.drawString(word, (float) (f.x(0) - fm.stringWidth(word) / 2.0), (float) (f.y(Field.HALF_WIDTH) + fm.getAscent() + 6));
    }

    private void drawZoom(Graphics2D g, FieldScale f) {
        g.setColor(new Color(255, 255, 255, 150));
        String zoom = String.format(Locale.ROOT, "scale %.0f%%", f.zoomPercent());
        g.setFont(getFont().deriveFont(11f));
        g.drawString(zoom, (float) f.x(-Field.HALF_LENGTH) + 4, (float) f.y(-Field.HALF_WIDTH) - 4);
    }
}
