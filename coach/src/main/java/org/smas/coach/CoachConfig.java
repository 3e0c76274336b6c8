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
 * Everything a {@link Coach} needs to start, in groups that each part of the coach takes whole. Build with
 * {@link #builder()}; every value has a default matching the simulator's defaults, so
 * {@code CoachConfig.builder().build()} plays with a simulator on the same machine. A new setting goes into its group
 * (with its default there) and, for the command line, into {@link CoachMain}.
 *
 * @param network where the coach listens and what it tells robots about the field's endpoints
 * @param side    the team the coach coaches
 * @param mode    coordination scheme (DESIGN.md §1)
 * @param permits how robots win and keep their permits
 * @param passes  how the coach passes: policy, the rated policy's margin and line-up, timeout, cool-down
 * @param roles   the standing roles and how they change: formation, goalie swap, support play
 * @param faults  faults injected into the instructions sent to robots ({@code --faults})
 */
public record CoachConfig(Network network, Side side, CoordinationMode mode, Permits permits, PassRules passes,
                          Roles roles, Faults faults) {

    public static final int DEFAULT_PORT = 40000;
    public static final Endpoint DEFAULT_VISION = new Endpoint("127.0.0.1", 40001);
    public static final Endpoint DEFAULT_SIM = new Endpoint("127.0.0.1", 40002);
    public static final long DEFAULT_GRACE_MILLIS = 3000;
    /** Robots write a heartbeat every second of silence: five missed ones mean the peer is gone or is no robot. */
    public static final long DEFAULT_IDLE_MILLIS = 5000;
    public static final int DEFAULT_SUPPORTERS = 0;

    public CoachConfig {
        Objects.requireNonNull(network, "network");
        Objects.requireNonNull(side, "side");
        Objects.requireNonNull(mode, "mode");
        Objects.requireNonNull(permits, "permits");
        Objects.requireNonNull(passes, "passes");
        Objects.requireNonNull(roles, "roles");
        Objects.requireNonNull(faults, "faults");
    }

    /**
     * The permit server's address and the endpoints permits name.
     *
     * @param bindHost      address the permit server listens on
     * @param port          permit server TCP port (0 = any free port)
     * @param vision        where the vision system listens for subscriptions; passed on in permits
     * @param sim           where robots send their actions; passed on in permits
     * @param advertiseHost when not {@code null}, replaces a loopback or wildcard host of {@code vision} and
     *                      {@code sim} in permits, so robots on other machines get an address they can reach
     */
    public record Network(String bindHost, int port, Endpoint vision, Endpoint sim, String advertiseHost) {
        public static final Network DEFAULT = new Network("127.0.0.1", DEFAULT_PORT, DEFAULT_VISION, DEFAULT_SIM, null);

        public Network {
            Objects.requireNonNull(bindHost, "bindHost");
            Objects.requireNonNull(vision, "vision");
            Objects.requireNonNull(sim, "sim");
            if (port < 0 || port > 65535) {
                throw new IllegalArgumentException("port must be 0..65535, got " + port);
            }
            if (advertiseHost != null && advertiseHost.isBlank()) {
                advertiseHost = null;
            }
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
    }

    /**
     * How robots win and keep their permits.
     *
     * @param secret      team secret robots must present, or {@code null} for none
     * @param graceMillis how long a dropped robot's id stays reserved for its reconnect
     * @param idleMillis  close a robot connection that sent nothing (no request, no heartbeat) this long; 0 = never
     */
    public record Permits(String secret, long graceMillis, long idleMillis) {
        public static final Permits DEFAULT = new Permits(null, DEFAULT_GRACE_MILLIS, DEFAULT_IDLE_MILLIS);

        public Permits {
            if (graceMillis < 0) {
                throw new IllegalArgumentException("grace period must be ≥ 0 ms, got " + graceMillis);
            }
            if (secret != null && secret.isEmpty()) {
                secret = null;
            }
            if (idleMillis < 0) {
                throw new IllegalArgumentException("idle timeout must be ≥ 0 ms, got " + idleMillis);
            }
        }
    }

    /**
     * The standing roles and how they change.
     *
     * @param formation       the standing roles the players start from ({@link Formation})
     * @param swapRule        when the goalie swap may hand the goal over ({@link GoalieSwap.Rule})
     * @param hysteresisRadii goalie-swap margin in robot radii (0 = the design)
     * @param supporters      how many teammates support the ball carrier at open spots (0 = no support play)
     */
    public record Roles(Formation formation, GoalieSwap.Rule swapRule, double hysteresisRadii, int supporters) {
        public static final Roles DEFAULT = new Roles(Formation.DEFAULT, GoalieSwap.Rule.DEFAULT,
                GoalieSwap.DEFAULT_MARGIN_RADII, DEFAULT_SUPPORTERS);

        public Roles {
            Objects.requireNonNull(formation, "formation");
            Objects.requireNonNull(swapRule, "swapRule");
            if (supporters < 0 || supporters > 3) {
                throw new IllegalArgumentException("supporters must be 0..3, got " + supporters);
            }
            if (!(hysteresisRadii >= 0) || Double.isInfinite(hysteresisRadii)) {
                throw new IllegalArgumentException("hysteresis must be a finite number ≥ 0, got " + hysteresisRadii);
            }
        }
    }

    /**
     * Faults injected into the instructions ({@code --faults}, {@code --faults-seed}).
     *
     * @param spec what to inject ({@link FaultSpec#NONE} for nothing; {@code null} means none)
     * @param seed seed of the injected faults
     */
    public record Faults(FaultSpec spec, long seed) {
        public static final Faults NONE = new Faults(FaultSpec.NONE, 1);

        public Faults {
            if (spec == null) {
                spec = FaultSpec.NONE;
            }
        }
    }

    public static Builder builder() {
        return new Builder(Network.DEFAULT, Side.WEST, CoordinationMode.SYNCHRONIZED, Permits.DEFAULT,
                PassRules.DEFAULT, Roles.DEFAULT, Faults.NONE);
    }

    /**
     * Builder with the defaults above. Immutable: every setter returns a new builder, so one that is handed on (the
     * defaults, a base for variants) never changes. A value out of range fails in its setter.
     */
    public static final class Builder {
        private final Network network;
        private final Side side;
        private final CoordinationMode mode;
        private final Permits permits;
        private final PassRules passes;
        private final Roles roles;
        private final Faults faults;

        private Builder(Network network, Side side, CoordinationMode mode, Permits permits, PassRules passes,
                        Roles roles, Faults faults) {
            this.network = network;
            this.side = side;
            this.mode = mode;
            this.permits = permits;
            this.passes = passes;
            this.roles = roles;
            this.faults = faults;
        }

        public Builder network(Network v) {
            return new Builder(v, side, mode, permits, passes, roles, faults);
        }

        public Builder side(Side v) {
            return new Builder(network, v, mode, permits, passes, roles, faults);
        }

        public Builder mode(CoordinationMode v) {
            return new Builder(network, side, v, permits, passes, roles, faults);
        }

        public Builder permits(Permits v) {
            return new Builder(network, side, mode, v, passes, roles, faults);
        }

        public Builder passes(PassRules v) {
            return new Builder(network, side, mode, permits, v, roles, faults);
        }

        public Builder roles(Roles v) {
            return new Builder(network, side, mode, permits, passes, v, faults);
        }

        public Builder faults(FaultSpec v, long seed) {
            return new Builder(network, side, mode, permits, passes, roles, new Faults(v, seed));
        }

        public Builder bindHost(String v) {
            Network n = network;
            return network(new Network(v, n.port(), n.vision(), n.sim(), n.advertiseHost()));
        }

        public Builder port(int v) {
            Network n = network;
            return network(new Network(n.bindHost(), v, n.vision(), n.sim(), n.advertiseHost()));
        }

        public Builder vision(Endpoint v) {
            Network n = network;
            return network(new Network(n.bindHost(), n.port(), v, n.sim(), n.advertiseHost()));
        }

        public Builder sim(Endpoint v) {
            Network n = network;
            return network(new Network(n.bindHost(), n.port(), n.vision(), v, n.advertiseHost()));
        }

        public Builder advertiseHost(String v) {
            Network n = network;
            return network(new Network(n.bindHost(), n.port(), n.vision(), n.sim(), v));
        }

        public Builder secret(String v) {
            return permits(new Permits(v, permits.graceMillis(), permits.idleMillis()));
        }

        public Builder graceMillis(long v) {
            return permits(new Permits(permits.secret(), v, permits.idleMillis()));
        }

        public Builder idleMillis(long v) {
            return permits(new Permits(permits.secret(), permits.graceMillis(), v));
        }

        public Builder passPolicy(PassPolicy v) {
            PassRules p = passes;
            return passes(new PassRules(v, p.marginS(), p.lineUpDeg(), p.timeoutFrames(), p.cooldownFrames()));
        }

        public Builder passMarginS(double v) {
            PassRules p = passes;
            return passes(new PassRules(p.policy(), v, p.lineUpDeg(), p.timeoutFrames(), p.cooldownFrames()));
        }

        public Builder passLineUpDeg(double v) {
            PassRules p = passes;
            return passes(new PassRules(p.policy(), p.marginS(), v, p.timeoutFrames(), p.cooldownFrames()));
        }

        public Builder passTimeoutFrames(int v) {
            PassRules p = passes;
            return passes(new PassRules(p.policy(), p.marginS(), p.lineUpDeg(), v, p.cooldownFrames()));
        }

        public Builder passCooldownFrames(int v) {
            PassRules p = passes;
            return passes(new PassRules(p.policy(), p.marginS(), p.lineUpDeg(), p.timeoutFrames(), v));
        }

        public Builder formation(Formation v) {
            return roles(new Roles(v, roles.swapRule(), roles.hysteresisRadii(), roles.supporters()));
        }

        public Builder swapRule(GoalieSwap.Rule v) {
            return roles(new Roles(roles.formation(), v, roles.hysteresisRadii(), roles.supporters()));
        }

        public Builder hysteresisRadii(double v) {
            return roles(new Roles(roles.formation(), roles.swapRule(), v, roles.supporters()));
        }

        public Builder supporters(int v) {
            return roles(new Roles(roles.formation(), roles.swapRule(), roles.hysteresisRadii(), v));
        }

        public CoachConfig build() {
            return new CoachConfig(network, side, mode, permits, passes, roles, faults);
        }
    }
}
