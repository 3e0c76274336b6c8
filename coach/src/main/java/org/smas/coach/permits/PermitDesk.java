package org.smas.coach.permits;

import java.net.InetSocketAddress;
import java.util.function.IntConsumer;
import java.util.function.LongSupplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.coach.CoachConfig;
import org.smas.coach.instructions.Broadcaster;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.Heartbeat;
import org.smas.protocol.Message;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PermitRequest;
import org.smas.transport.ConnectionHandler;
import org.smas.transport.TcpConnection;

/**
 * The permit server's connection handler: answers permit requests with a grant (robot id plus the vision
 * and simulator endpoints) or a decline, opens the robot's instruction channel, and on a dropped
 * connection turns the permit into a reservation. A declined connection stays open, so the robot may ask
 * again later (for instance once a reservation lapses). Runs on transport threads.
 */
public final class PermitDesk implements ConnectionHandler {

    private static final Logger LOG = LoggerFactory.getLogger(PermitDesk.class);

    private final CoachConfig config;
    private final PermitRegistry registry;
    private final Broadcaster broadcaster;
    private final LongSupplier tags;
    private final LongSupplier clock;
    private final IntConsumer onGrant;
    /** Challenge–response under a team secret, or {@code null} without one. */
    private final PermitChallenges challenges;

    /**
     * @param tags    the coach's message tag source
     * @param clock   wall clock in ms (for last-seen times)
     * @param onGrant told the robot id of each grant (the coach then instructs it on the next frame)
     */
    public PermitDesk(CoachConfig config, PermitRegistry registry, Broadcaster broadcaster, LongSupplier tags,
                      LongSupplier clock, IntConsumer onGrant) {
        this.config = config;
        this.registry = registry;
        this.broadcaster = broadcaster;
        this.tags = tags;
        this.clock = clock;
        this.onGrant = onGrant;
        String secret = config.permits().secret();
        this.challenges = secret == null ? null : new PermitChallenges(org.smas.auth.TeamSecret.of(secret), clock);
    }

    @Override
    public void onConnect(TcpConnection connection) {
        LOG.debug("connection from {}", connection.remoteAddress());
    }

    @Override
    public void onMessage(TcpConnection connection, Message message) {
        if (message instanceof PermitRequest req) {
            answer(connection, req);
        } else if (message instanceof Heartbeat) {
            touch(connection);
        } else {
            touch(connection);
            LOG.debug("ignored {} from {}", message.getClass().getSimpleName(), connection.remoteAddress());
        }
    }

    private void answer(TcpConnection connection, PermitRequest req) {
        InetSocketAddress remote = connection.remoteAddress();
        String host = remote == null ? "?" : remote.getAddress() != null
                ? remote.getAddress().getHostAddress() : remote.getHostString();
        String shown = remote == null ? "?" : host + ":" + remote.getPort();
        PermitChallenges.Pass pass = null;
        if (challenges != null) {
            PermitChallenges.Step step = challenges.check(connection, req);
            if (step instanceof PermitChallenges.Challenge c) {
                connection.send(new PermitDecline(tags.getAsLong(), DeclineReason.CHALLENGE,
                        "answer the challenge", c.coachNonce()));
                return;
            }
            if (step instanceof PermitChallenges.Refuse r) {
                registry.declinedAtDesk(shown, r.text());
                connection.send(new PermitDecline(tags.getAsLong(), DeclineReason.BAD_SECRET, r.text()));
                return;
            }
            pass = (PermitChallenges.Pass) step;
        }
        PermitRegistry.Outcome outcome = registry.request(connection, host, shown, req, pass != null);
        if (outcome instanceof PermitRegistry.Granted g) {
            broadcaster.attach(g.robotId(), connection, clock.getAsLong());
            connection.send(new PermitGrant(tags.getAsLong(), g.robotId(), config.side(), config.mode(),
                    config.network().advertisedVision(), config.network().advertisedSim(),
                    pass == null ? null : challenges.grantAuth(pass, g.robotId())));
            onGrant.accept(g.robotId());
        } else if (outcome instanceof PermitRegistry.Declined d) {
            connection.send(new PermitDecline(tags.getAsLong(), d.reason(), d.text()));
        }
    }

    private void touch(TcpConnection connection) {
        int id = registry.robotOf(connection);
        if (id > 0) {
            broadcaster.touch(id, clock.getAsLong());
        }
    }

    @Override
    public void onDisconnect(TcpConnection connection) {
        if (challenges != null) {
            challenges.forget(connection);
        }
        int id = registry.release(connection);
        if (id > 0) {
            broadcaster.detach(id, connection);
        } else {
            LOG.debug("connection from {} closed (no permit)", connection.remoteAddress());
        }
    }
}
