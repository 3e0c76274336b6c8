package org.smas.coach;

import java.util.Objects;
import org.smas.coach.formation.Formation;
import org.smas.coach.passes.PassPolicy;
import org.smas.coach.passes.PassRules;
import org.smas.coach.roles.GoalieSwap;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Endpoint;
import org.smas.protocol.Side;
import org.smas.transport.fault.FaultSpec;

/**
 * Everything a {@link Coach} needs to start. Build with {@link #builder()}; every value has a default
 * matching the simulator's defaults, so {@code CoachConfig.builder().build()} plays with a simulator on the
 * same machine.
 *
 * @param bindHost           address the permit server listens on
 * @param port               permit server TCP port (0 = any free port)
 * @param vision             where the vision system listens for subscriptions; passed on in permits
 * @param sim                where robots send their actions; passed on in permits
 * @param advertiseHost      when not {@code null}, replaces a loopback or wildcard host of {@code vision} and
 *                           {@code sim} in permits, so robots on other machines get an address they can reach
 * @param side               the team the coach coaches
 * @param mode               coordination scheme (SPEC §1)
 * @param hysteresisRadii    goalie-swap margin in robot radii (0 = the design)
 * @param graceMillis        how long a dropped robot's id stays reserved for its reconnect
 * @param secret             team secret robots must present, or {@code null} for none
 * @param passes             how the coach passes: policy, the rated policy's margin, timeout, cool-down
 * @param swapRule           when the goalie swap may hand the goal over ({@link GoalieSwap.Rule})
 * @param supporters         how many teammates support the ball carrier at open spots (0 = no support play)
 * @param formation          the standing roles the players start from ({@link Formation})
 * @param faults             faults injected into the instructions sent to robots ({@code --faults})
 * @param faultsSeed         seed of the injected faults
 * @param idleMillis         close a robot connection that sent nothing (no request, no heartbeat) this long;
 *                           0 = never
 */
public record CoachConfig(String bindHost, int port, Endpoint vision, Endpoint sim, String advertiseHost,
                          Side side, CoordinationMode mode, double hysteresisRadii, long graceMillis,
                          String secret, PassRules passes, FaultSpec faults, long faultsSeed, long idleMillis,
                          GoalieSwap.Rule swapRule, int supporters, Formation formation) {

    public static final int DEFAULT_PORT = 40000;
    public static final Endpoint DEFAULT_VISION = new Endpoint("127.0.0.1", 40001);
    public static final Endpoint DEFAULT_SIM = new Endpoint("127.0.0.1", 40002);
    public static final long DEFAULT_GRACE_MILLIS = 3000;
    /** Robots write a heartbeat every second of silence: five missed ones mean the peer is gone or is no robot. */
    public static final long DEFAULT_IDLE_MILLIS = 5000;
    public static final int DEFAULT_SUPPORTERS = 0;

    public CoachConfig {
        Objects.requireNonNull(bindHost, "bindHost");
        Objects.requireNonNull(vision, "vision");
        Objects.requireNonNull(sim, "sim");
        Objects.requireNonNull(side, "side");
        Objects.requireNonNull(mode, "mode");
        Objects.requireNonNull(passes, "passes");
        Objects.requireNonNull(swapRule, "swapRule");
        Objects.requireNonNull(formation, "formation");
        if (supporters < 0 || supporters > 3) {
            throw new IllegalArgumentException("supporters must be 0..3, got " + supporters);
        }
        if (port < 0 || port > 65535) {
            throw new IllegalArgumentException("port must be 0..65535, got " + port);
        }
        if (!(hysteresisRadii >= 0) || Double.isInfinite(hysteresisRadii)) {
            throw new IllegalArgumentException("hysteresis must be a finite number ≥ 0, got " + hysteresisRadii);
        }
        if (graceMillis < 0) {
            throw new IllegalArgumentException("grace period must be ≥ 0 ms, got " + graceMillis);
        }
        if (advertiseHost != null && advertiseHost.isBlank()) {
            advertiseHost = null;
        }
        if (secret != null && secret.isEmpty()) {
            secret = null;
        }
        if (faults == null) {
            faults = FaultSpec.NONE;
        }
        if (idleMillis < 0) {
            throw new IllegalArgumentException("idle timeout must be ≥ 0 ms, got " + idleMillis);
        }
    }

    public static Builder builder() {
        return new Builder();
    }

    /** The vision endpoint as robots are told it. */
    public Endpoint advertisedVision() {
        return advertised(vision);
    }

    /** The simulator endpoint as robots are told it. */
    public Endpoint advertisedSim() {
        return advertised(sim);
    }

    private Endpoint advertised(Endpoint e) {
        if (advertiseHost == null || !isLocalOnly(e.host())) {
            return e;
        }
        return new Endpoint(advertiseHost, e.port());
    }

    private static boolean isLocalOnly(String host) {
        return host.equals("localhost") || host.startsWith("127.") || host.equals("0.0.0.0")
                || host.equals("::1") || host.equals("::");
    }

    /** Fluent builder with the defaults above. */
    public static final class Builder {
        private String bindHost = "127.0.0.1";
        private int port = DEFAULT_PORT;
        private Endpoint vision = DEFAULT_VISION;
        private Endpoint sim = DEFAULT_SIM;
        private String advertiseHost;
        private Side side = Side.WEST;
        private CoordinationMode mode = CoordinationMode.SYNCHRONIZED;
        private double hysteresisRadii = GoalieSwap.DEFAULT_MARGIN_RADII;
        private long graceMillis = DEFAULT_GRACE_MILLIS;
        private String secret;
        private int passTimeoutFrames = PassRules.DEFAULT_TIMEOUT_FRAMES;
        private int passCooldownFrames = PassRules.DEFAULT_COOLDOWN_FRAMES;
        private FaultSpec faults = FaultSpec.NONE;
        private long faultsSeed = 1;
        private long idleMillis = DEFAULT_IDLE_MILLIS;
        private PassPolicy passPolicy = PassPolicy.RATED;
        private double passMarginS = PassRules.DEFAULT_MARGIN_S;
        private double passLineUpDeg = PassRules.DEFAULT_LINE_UP_DEG;
        private GoalieSwap.Rule swapRule = GoalieSwap.Rule.DEFAULT;
        private int supporters = DEFAULT_SUPPORTERS;
        private Formation formation = Formation.DEFAULT;

        private Builder() {
        }

        public Builder bindHost(String v) {
            bindHost = v;
            return this;
        }

        public Builder port(int v) {
            port = v;
            return this;
        }

        public Builder vision(Endpoint v) {
            vision = v;
            return this;
        }

        public Builder sim(Endpoint v) {
            sim = v;
            return this;
        }

        public Builder advertiseHost(String v) {
            advertiseHost = v;
            return this;
        }

        public Builder side(Side v) {
            side = v;
            return this;
        }

        public Builder mode(CoordinationMode v) {
            mode = v;
            return this;
        }

        public Builder hysteresisRadii(double v) {
            hysteresisRadii = v;
            return this;
        }

        public Builder graceMillis(long v) {
            graceMillis = v;
            return this;
        }

        public Builder secret(String v) {
            secret = v;
            return this;
        }

        public Builder passTimeoutFrames(int v) {
            passTimeoutFrames = v;
            return this;
        }

        public Builder passCooldownFrames(int v) {
            passCooldownFrames = v;
            return this;
        }

        public Builder faults(FaultSpec v, long seed) {
            faults = v;
            faultsSeed = seed;
            return this;
        }

        public Builder idleMillis(long v) {
            idleMillis = v;
            return this;
        }

        public Builder passPolicy(PassPolicy v) {
            passPolicy = v;
            return this;
        }

        public Builder passLineUpDeg(double v) {
            passLineUpDeg = v;
            return this;
        }

        public Builder passMarginS(double v) {
            passMarginS = v;
            return this;
        }

        public Builder swapRule(GoalieSwap.Rule v) {
            swapRule = v;
            return this;
        }

        public Builder supporters(int v) {
            supporters = v;
            return this;
        }

        public Builder formation(Formation v) {
            formation = v;
            return this;
        }

        public CoachConfig build() {
            return new CoachConfig(bindHost, port, vision, sim, advertiseHost, side, mode, hysteresisRadii,
                    graceMillis, secret, new PassRules(passPolicy, passMarginS, passLineUpDeg,
                            passTimeoutFrames, passCooldownFrames),
                    faults, faultsSeed, idleMillis, swapRule, supporters, formation);
        }
    }
}
