package org.smas.rcs;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Objects;

import org.smas.protocol.Endpoint;
import org.smas.transport.fault.FaultSpec;

/**
 * Settings of one robot control system.
 *
 * @param coach             the coach's permit server
 * @param fclDir            directory of edited rule files, or {@code null} for the bundled ones
 * @param bindHost          local address of the UDP socket (vision in, actions out); "0.0.0.0" = every interface
 * @param name              display name sent with the permit request, or {@code null}
 * @param secret            team secret, or {@code null}
 * @param answerTimeout     in lockstep, how long a frame waits for the coach's answer before it is decided anyway
 * @param minBackoff        first reconnect delay after losing the coach
 * @param maxBackoff        longest reconnect delay
 * @param heartbeatInterval heartbeat on the coach connection after this much write silence
 * @param resubscribeAfter  subscribe to vision again when no frame came for this long
 * @param faults            faults injected into the actions sent to the simulator ({@code --faults})
 * @param faultsSeed        seed of the injected faults (mixed with the name, so robots differ)
 */
record RcsConfig(Endpoint coach, Path fclDir, String bindHost, String name, String secret,
                        Duration answerTimeout, Duration minBackoff, Duration maxBackoff, Duration heartbeatInterval,
                        Duration resubscribeAfter, FaultSpec faults, long faultsSeed) {

    public RcsConfig {
        Objects.requireNonNull(coach, "coach");
        Objects.requireNonNull(bindHost, "bindHost");
        if (answerTimeout.isNegative() || minBackoff.isNegative() || maxBackoff.compareTo(minBackoff) < 0
                || heartbeatInterval.isNegative() || resubscribeAfter.isNegative() || resubscribeAfter.isZero()) {
            throw new IllegalArgumentException("bad timing settings");
        }
        if (faults == null) {
            faults = FaultSpec.NONE;
        }
    }

    /** Defaults: every interface, 200 ms answer timeout, back-off 100 ms … 2 s, heartbeat 1 s, resubscribe 1 s. */
    public static RcsConfig defaults(Endpoint coach) {
        return new RcsConfig(coach, null, "0.0.0.0", null, null, Duration.ofMillis(200), Duration.ofMillis(100),
                Duration.ofSeconds(2), Duration.ofSeconds(1), Duration.ofSeconds(1), FaultSpec.NONE, 1);
    }

    public RcsConfig withFclDir(Path dir) {
        return new RcsConfig(coach, dir, bindHost, name, secret, answerTimeout, minBackoff, maxBackoff,
                heartbeatInterval, resubscribeAfter, faults, faultsSeed);
    }

    public RcsConfig withBindHost(String host) {
        return new RcsConfig(coach, fclDir, host, name, secret, answerTimeout, minBackoff, maxBackoff,
                heartbeatInterval, resubscribeAfter, faults, faultsSeed);
    }

    public RcsConfig withName(String n) {
        return new RcsConfig(coach, fclDir, bindHost, n, secret, answerTimeout, minBackoff, maxBackoff,
                heartbeatInterval, resubscribeAfter, faults, faultsSeed);
    }

    public RcsConfig withSecret(String s) {
        return new RcsConfig(coach, fclDir, bindHost, name, s, answerTimeout, minBackoff, maxBackoff,
                heartbeatInterval, resubscribeAfter, faults, faultsSeed);
    }

    public RcsConfig withAnswerTimeout(Duration d) {
        return new RcsConfig(coach, fclDir, bindHost, name, secret, d, minBackoff, maxBackoff, heartbeatInterval,
                resubscribeAfter, faults, faultsSeed);
    }

    public RcsConfig withBackoff(Duration min, Duration max) {
        return new RcsConfig(coach, fclDir, bindHost, name, secret, answerTimeout, min, max, heartbeatInterval,
                resubscribeAfter, faults, faultsSeed);
    }

    /** Injects {@code spec}'s faults into the actions this robot sends. */
    public RcsConfig withFaults(FaultSpec spec, long seed) {
        return new RcsConfig(coach, fclDir, bindHost, name, secret, answerTimeout, minBackoff, maxBackoff,
                heartbeatInterval, resubscribeAfter, spec, seed);
    }
}
