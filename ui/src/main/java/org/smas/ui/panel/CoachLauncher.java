package org.smas.ui.panel;

import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.SwingWorker;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.coach.Coach;
import org.smas.coach.CoachConfig;

/**
 * Starts the coaching system in this process, off the Swing thread (it opens sockets), and holds it until the
 * panel closes. State changes are reported on the Swing thread.
 */
final class CoachLauncher implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(CoachLauncher.class);

    enum State { IDLE, STARTING, RUNNING, FAILED, CLOSED }

    private volatile Coach coach;
    private volatile State state = State.IDLE;
    private volatile String failure;

    /** Starts the coach unless it runs or is starting; {@code onChange} hears the outcome on the Swing thread. */
    void start(Supplier<CoachConfig> config, Consumer<State> onChange) {
        if (state == State.STARTING || state == State.RUNNING || state == State.CLOSED) {
            return;
        }
        state = State.STARTING;
        onChange.accept(state);
        new SwingWorker<Coach, Void>() {
            @Override
            protected Coach doInBackground() {
                return Coach.start(config.get()); // may resolve this machine's address: off the Swing thread
            }

            @Override
            protected void done() {
                try {
                    Coach c = get();
                    if (state == State.CLOSED) {
                        c.close();
                        return;
                    }
                    coach = c;
                    state = State.RUNNING;
                } catch (ExecutionException e) {
                    failure = e.getCause() == null ? e.toString() : e.getCause().getMessage();
                    LOG.error("the coach did not start: {}", failure);
                    state = State.FAILED;
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    state = State.FAILED;
                }
                onChange.accept(state);
            }
        }.execute();
    }

    State state() {
        return state;
    }

    /** The running coach, or {@code null}. */
    Coach coach() {
        return coach;
    }

    /** Why the last start failed, or {@code null}. */
    String failure() {
        return failure;
    }

    @Override
    public void close() {
        state = State.CLOSED;
        Coach c = coach;
        coach = null;
        if (c != null) {
            c.close();
        }
    }
}
