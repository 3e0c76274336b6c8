package org.smas.ui.panel;

import java.awt.Color;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.event.MouseEvent;
import java.util.List;
import java.util.function.LongFunction;
import javax.swing.JSlider;
import javax.swing.plaf.basic.BasicSliderUI;
import org.smas.protocol.Side;
import org.smas.sim.play.Goal;

/**
 * The replay's seek slider over the whole match, one value per tick, with every goal marked in the scoring
 * team's colour. A click on the track jumps there (and drags on from there); the tooltip tells the time under
 * the mouse, or the goal. Swing thread only.
 */
final class SeekSlider extends JSlider {
    /** Half-width of a goal mark, pixels. */
    private static final int MARK = 5;

    private final transient List<Goal> goals;
    private final transient LongFunction<String> describeTick;
    private final transient LongFunction<String> describeGoal;

    /**
     * @param lastTick     the last tick (the slider runs from 0)
     * @param goals        goals to mark
     * @param describeTick tooltip text for a tick
     * @param describeGoal tooltip text for the goal at its index
     */
    SeekSlider(long lastTick, List<Goal> goals, LongFunction<String> describeTick, LongFunction<String> describeGoal) {
        super(0, (int) Math.min(Integer.MAX_VALUE, lastTick), 0);
        this.goals = List.copyOf(goals);
        this.describeTick = describeTick;
        this.describeGoal = describeGoal;
        setName("seek");
        setFocusable(false); // the window's keys (←/→, Home/End) must not move the slider by itself
        setToolTipText("");
        setBorder(javax.swing.BorderFactory.createEmptyBorder(6, 0, 0, 0)); // room for the goal marks
        updateUI();
    }

    @Override
    public void updateUI() {
        setUI(new Ui(this));
    }

    /** The x pixel of a tick on the track. */
    int xOf(long tick) {
        return ((Ui) getUI()).xOf(tick);
    }

    /** The tick at an x pixel of the track. */
    int tickAt(int x) {
        return ((Ui) getUI()).tickAt(x);
    }

    /** The goal whose mark is under the x pixel, or −1. */
    int goalAt(int x) {
        if (goals == null) {
            return -1;
        }
        int best = -1;
        int bestDistance = MARK + 1;
        for (int i = 0; i < goals.size(); i++) {
            int d = Math.abs(xOf(goals.get(i).tick()) - x);
            if (d < bestDistance) {
                best = i;
                bestDistance = d;
            }
        }
        return best;
    }

    List<Goal> goals() {
        return goals;
    }

    @Override
    public String getToolTipText(MouseEvent e) {
        if (describeTick == null) {
            return null;
        }
        int g = goalAt(e.getX());
        return g >= 0 ? describeGoal.apply(g) : describeTick.apply(tickAt(e.getX()));
    }

    private static final class Ui extends BasicSliderUI {
        Ui(JSlider s) {
            super(s);
        }

        int xOf(long tick) {
            return xPositionForValue((int) Math.min(Integer.MAX_VALUE, tick));
        }

        int tickAt(int x) {
            return valueForXPosition(x);
        }

        @Override
        protected java.awt.Dimension getThumbSize() {
            return new java.awt.Dimension(12, 22);
        }

        @Override
        public void paintTrack(Graphics g0) {
            Graphics2D g = (Graphics2D) g0.create();
            try {
                g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
                int mid = trackRect.y + trackRect.height / 2;
                // the whole match, and the part played left of the thumb
                g.setColor(new Color(0xc8c8c8));
                g.fillRoundRect(trackRect.x, mid - 3, trackRect.width, 6, 6, 6);
                g.setColor(FieldView.GRASS);
                int played = xPositionForValue(slider.getValue());
                g.fillRoundRect(trackRect.x, mid - 3, Math.max(0, played - trackRect.x), 6, 6, 6);
                List<Goal> goals = ((SeekSlider) slider).goals;
                if (goals == null) {
                    return;
                }
                for (Goal goal : goals) {
                    int x = xOf(goal.tick());
                    Color c = goal.side() == Side.WEST ? FieldView.WEST : FieldView.EAST;
                    // a downward triangle above the bar and a line across it
                    int top = mid - 4 - 2 * MARK;
                    Polygon p = new Polygon(new int[] {x - MARK, x + MARK, x}, new int[] {top, top, top + 2 * MARK}, 3);
                    g.setColor(c);
                    g.fillPolygon(p);
                    g.fillRect(x - 1, mid - 5, 3, 10);
                    g.setColor(Color.WHITE);
                    g.drawPolygon(p);
                }
            } finally {
                g.dispose();
            }
        }

        @Override
        public void paintThumb(Graphics g0) {
            Graphics2D g = (Graphics2D) g0.create();
            try {
                g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
                Rectangle r = thumbRect;
                int w = 10;
                int h = 18;
                int x = r.x + (r.width - w) / 2;
                int y = r.y + (r.height - h) / 2;
                g.setColor(slider.isEnabled() ? new Color(0x263238) : Color.GRAY);
                g.fillRoundRect(x, y, w, h, 5, 5);
                g.setColor(Color.WHITE);
                g.drawRoundRect(x, y, w, h, 5, 5);
            } finally {
                g.dispose();
            }
        }

        @Override
        public void paintFocus(Graphics g) {
            // never focused: the window's keys move it
        }

        @Override
        protected TrackListener createTrackListener(JSlider s) {
            return new TrackListener() {
                @Override
                public void mousePressed(MouseEvent e) {
                    if (slider.isEnabled() && !thumbRect.contains(e.getX(), e.getY())) {
                        // jump to the click, then drag the thumb from there
                        slider.setValueIsAdjusting(true);
                        slider.setValue(valueForXPosition(e.getX()));
                        calculateThumbLocation();
                    }
                    super.mousePressed(e);
                }
            };
        }
    }
}
