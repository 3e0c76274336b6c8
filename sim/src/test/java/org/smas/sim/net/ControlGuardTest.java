package org.smas.sim.net;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.smas.vision.Subscriber;

class ControlGuardTest {
    private static final long MS = 1_000_000L;
    private final AtomicLong clock = new AtomicLong(1_000 * MS);
    private final List<Subscriber> subs = new ArrayList<>();
    private final ControlGuard guard = new ControlGuard(() -> List.copyOf(subs), 500, 10_000, clock::get);

    private static InetSocketAddress at(String host, int port) throws Exception {
        return new InetSocketAddress(InetAddress.getByName(host), port);
    }

    private void subscribe(String host, int port, int robot, Instant lastSeen) throws Exception {
        subs.add(new Subscriber(InetAddress.getByName(host), port, robot, 7, lastSeen.minusSeconds(1), lastSeen));
    }

    private void later(long millis) {
        clock.addAndGet(millis * MS);
    }

    @Test
    void onlyTheSubscribersAddressMayCommandItsRobot() throws Exception {
        subscribe("10.0.0.5", 5000, 7, Instant.now());
        assertThat(guard.admits(7, at("10.0.0.5", 6000))).isTrue();
        assertThat(guard.admits(7, at("10.0.0.66", 6000))).isFalse();
        assertThat(guard.refusedNotSubscriber()).isEqualTo(1);
        // another robot without a subscriber is not bound to that address
        assertThat(guard.admits(8, at("10.0.0.66", 6000))).isTrue();
    }

    @Test
    void aLiveSourceKeepsItsRobotAndOnlyARestartedSubscriberTakesOver() throws Exception {
        subscribe("10.0.0.5", 5000, 7, Instant.now());
        assertThat(guard.admits(7, at("10.0.0.5", 6000))).isTrue();
        later(100);
        assertThat(guard.admits(7, at("10.0.0.5", 6001))).as("second process on the holder's host").isFalse();
        later(100);
        assertThat(guard.admits(7, at("10.0.0.5", 6000))).isTrue();
        assertThat(guard.refusedHeldByOther()).isEqualTo(1);
        later(600);
        assertThat(guard.admits(7, at("10.0.0.5", 6001))).as("a stalled holder is not a dead one").isFalse();
        // the restarted controller subscribes from a new port, then acts
        subs.add(new Subscriber(InetAddress.getByName("10.0.0.5"), 5001, 7, 7, Instant.now().plusMillis(5),
                Instant.now().plusMillis(5)));
        later(30);
        assertThat(guard.admits(7, at("10.0.0.5", 6001))).as("restarted after the hold time").isTrue();
        later(10);
        assertThat(guard.admits(7, at("10.0.0.5", 6000))).as("the old source lost it").isFalse();
    }

    @Test
    void withoutSubscribersASilentSourceLosesItsRobotAfterTheHoldTime() throws Exception {
        assertThat(guard.admits(9, at("10.0.0.5", 6000))).isTrue();
        later(100);
        assertThat(guard.admits(9, at("10.0.0.5", 6001))).isFalse();
        later(501);
        assertThat(guard.admits(9, at("10.0.0.5", 6001))).isTrue();
    }

    @Test
    void aLaterClaimFromAnotherAddressIsRefusedAndCountedOnce() throws Exception {
        Instant now = Instant.now();
        subscribe("10.0.0.5", 5000, 7, now);
        subscribe("10.0.0.9", 5000, 7, now);
        assertThat(guard.admits(7, at("10.0.0.9", 6000))).isFalse();
        later(300);
        assertThat(guard.admits(7, at("10.0.0.9", 6000))).isFalse();
        assertThat(guard.claimsRefused()).isEqualTo(1);
        assertThat(guard.admits(7, at("10.0.0.5", 6000))).isTrue();
    }

    @Test
    void aSubscriptionThatStoppedRenewingHoldsNothing() throws Exception {
        Instant now = Instant.now();
        subscribe("10.0.0.5", 5000, 7, now.minusSeconds(30));
        subscribe("10.0.0.9", 5000, 7, now);
        assertThat(guard.admits(7, at("10.0.0.9", 6000))).isTrue();
        assertThat(guard.claimsRefused()).isZero();
    }
}
