package org.smas.sim;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.GameState;
import org.smas.sim.play.Goal;

/** The engine's listeners: each is told in turn, and one that throws does not stop the match or the others. */
final class MatchListeners {
    private static final Logger LOG = LoggerFactory.getLogger(MatchListeners.class);

    private final List<MatchListener> listeners = new CopyOnWriteArrayList<>();

    void add(MatchListener l) {
        listeners.add(l);
    }

    void stateChanged(GameState from, GameState to) {
        for (MatchListener l : listeners) {
            safely(() -> l.onStateChange(from, to));
        }
    }

    void afterTick(WorldSnapshot s) {
        for (MatchListener l : listeners) {
            safely(() -> l.afterTick(s));
        }
    }

    void goal(Goal g, WorldSnapshot s) {
        for (MatchListener l : listeners) {
            safely(() -> l.onGoal(g, s));
        }
    }

    private static void safely(Runnable r) {
        try {
            r.run();
        } catch (RuntimeException e) {
            LOG.warn("match listener failed: {}", e.toString());
        }
    }
}
