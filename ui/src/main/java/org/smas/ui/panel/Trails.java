package org.smas.ui.panel;

import java.awt.geom.Path2D;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;

/**
 * Recent positions of the ball and of every robot, one sample per new tick, for drawing trails. Restarts
 * when play jumps (a goal's kick-off). Swing thread only.
 */
final class Trails {
    static final int LENGTH = 80;
    /** A jump larger than this between two samples (field units) cuts the trail. */
    private static final double JUMP = 0.3;
    private static final int BODIES = 11; // ball + ten robots

    private final double[][] xs = new double[BODIES][LENGTH];
    private final double[][] ys = new double[BODIES][LENGTH];
    private final int[] count = new int[BODIES];
    private final int[] head = new int[BODIES];
    private long lastTick = -1;

    void sample(WorldSnapshot s) {
        if (s.time().tick() == lastTick) {
            return;
        }
        if (s.time().tick() < lastTick) {
            clear();
        }
        lastTick = s.time().tick();
        add(0, s.ball().x(), s.ball().y());
        for (int i = 0; i < s.robots().size() && i + 1 < BODIES; i++) {
            RobotView r = s.robots().get(i);
            add(i + 1, r.x(), r.y());
        }
    }

    private void add(int body, double x, double y) {
        if (count[body] > 0) {
            int last = (head[body] + LENGTH - 1) % LENGTH;
            if (Math.hypot(x - xs[body][last], y - ys[body][last]) > JUMP) {
                count[body] = 0;
            }
        }
        xs[body][head[body]] = x;
        ys[body][head[body]] = y;
        head[body] = (head[body] + 1) % LENGTH;
        count[body] = Math.min(LENGTH, count[body] + 1);
    }

    void clear() {
        java.util.Arrays.fill(count, 0);
        lastTick = -1;
    }

    /** Samples held for a body (0 = ball, 1.. = robots in snapshot order). */
    int size(int body) {
        return count[body];
    }

    /** The trail of a body in screen coordinates, oldest first, or {@code null} with fewer than two samples. */
    Path2D path(int body, FieldScale f) {
        int n = count[body];
        if (n < 2) {
            return null;
        }
        Path2D.Double p = new Path2D.Double();
        int start = (head[body] + LENGTH - n) % LENGTH;
        for (int k = 0; k < n; k++) {
            int i = (start + k) % LENGTH;
            double px = f.x(xs[body][i]);
            double py = f.y(ys[body][i]);
            if (k == 0) {
                p.moveTo(px, py);
            } else {
                p.lineTo(px, py);
            }
        }
        return p;
    }
}
