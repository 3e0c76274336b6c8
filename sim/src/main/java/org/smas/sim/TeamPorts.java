package org.smas.sim;

import java.io.IOException;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.IntPredicate;
import org.smas.auth.Session;
import org.smas.auth.SessionSigner;
import org.smas.auth.TeamSecret;
import org.smas.protocol.InstructionCopy;
import org.smas.sim.net.AuthenticatedIntake;
import org.smas.sim.net.CopyGate;
import org.smas.sim.net.FaultyVisionPublisher;
import org.smas.sim.net.FramePublisher;
import org.smas.sim.net.InstructionIntake;
import org.smas.sim.net.TeamGate;
import org.smas.sim.net.VisionPublisher;
import org.smas.transport.MessageHandler;
import org.smas.transport.TransportStats;
import org.smas.transport.UdpTransport;
import org.smas.transport.fault.FaultInjector;
import org.smas.transport.fault.FaultSpec;
import org.smas.transport.fault.FaultStats;
import org.smas.transport.fault.FaultyMessageHandler;
import org.smas.transport.fault.FaultyUdpSender;
import org.smas.vision.VisionOptions;
import org.smas.vision.VisionSystem;

/**
 * The ports one team's processes talk to: a vision system (frames signed under the team's secret) and an action
 * port whose gates take only the team's robots' actions ({@link TeamGate}, when two coached teams meet), signed
 * under its secret ({@link AuthenticatedIntake}), and only its own coach's instruction copies ({@link CopyGate} in
 * front of the side's {@link InstructionIntake}). A simulator has one; two coached teams get one each, with their own
 * secrets, so neither can speak for the other. The engine's one action intake takes what the gates let through.
 */
final class TeamPorts implements AutoCloseable {
    /** Without a secret: silence after which another source may send the coach's copies (a restarted coach). */
    private static final long COACH_HOLD_MS = 2000;

    private final VisionSystem vision;
    private final UdpTransport actions;
    private final AuthenticatedIntake authGate;
    private final TeamGate teamGate;
    private final InstructionIntake copies;
    private final FaultyVisionPublisher faultyPublisher;
    private final FaultInjector actionFaults;

    private TeamPorts(VisionSystem vision, UdpTransport actions, AuthenticatedIntake authGate, TeamGate teamGate,
                      InstructionIntake copies, FaultyVisionPublisher faultyPublisher, FaultInjector actionFaults) {
        this.vision = vision;
        this.actions = actions;
        this.authGate = authGate;
        this.teamGate = teamGate;
        this.copies = copies;
        this.faultyPublisher = faultyPublisher;
        this.actionFaults = actionFaults;
    }

    /**
     * Opens the team's two ports.
     *
     * @param vo      the vision system's options (bind, port, extra target), without sessions yet
     * @param ours    the robots whose actions this port takes, or {@code null} for all (one port for the match)
     * @param copies  the intake of this team's coach's copies
     * @param streams prefix of the fault streams' names ("" for the match's first team)
     */
    static TeamPorts open(MatchEngine engine, VisionOptions vo, String bind, int actionPort, TeamSecret secret,
                          Session session, NetworkSettings network, IntPredicate ours, InstructionIntake copies,
                          String streams) throws IOException {
        VisionOptions options = secret == null ? vo : vo.withSessions(new SessionSigner(secret, session));
        VisionSystem vision = VisionSystem.start(options);
        AuthenticatedIntake authGate = secret == null ? null
                : new AuthenticatedIntake(engine.intake(), secret, session);
        MessageHandler verified = authGate != null ? authGate : engine.intake();
        TeamGate teamGate = ours == null ? null : new TeamGate(ours, verified);
        MessageHandler intake = teamGate != null ? teamGate : verified;
        // the action port hands over to the fault layer, once it exists, without re-binding
        AtomicReference<MessageHandler> actionTarget = new AtomicReference<>(intake);
        // the coach's instruction copies share the action port; only this team's coach's are taken (CopyGate)
        copies.guardWith(new CopyGate(secret, session, COACH_HOLD_MS, System::nanoTime));
        FaultSpec faults = network.faults();
        try {
            UdpTransport actions = UdpTransport.bind(bind, actionPort, (m, sender) -> {
                if (m instanceof InstructionCopy) {
                    copies.onMessage(m, sender);
                } else {
                    actionTarget.get().onMessage(m, sender);
                }
            });
            FaultyVisionPublisher faultyPublisher = null;
            FaultInjector actionFaults = null;
            if (!faults.isNone()) {
                actionFaults = new FaultInjector(faults,
                        FaultSpec.streamSeed(network.faultsSeed(), streams + FaultSpec.ACTIONS_STREAM), actions.executor());
                actionTarget.set(new FaultyMessageHandler(intake, actionFaults));
                // frames leave from the vision socket: subscribers take frames only from the vision endpoint
                faultyPublisher = new FaultyVisionPublisher(vision, FaultyUdpSender.over(vision.transport(), faults,
                        FaultSpec.streamSeed(network.faultsSeed(), streams + FaultSpec.VISION_STREAM)));
            }
            return new TeamPorts(vision, actions, authGate, teamGate, copies, faultyPublisher, actionFaults);
        } catch (IOException | RuntimeException e) {
            vision.close();
            throw e;
        }
    }

    VisionSystem vision() {
        return vision;
    }

    /** The signed-action gate under a team secret, or {@code null} without one. */
    AuthenticatedIntake authGate() {
        return authGate;
    }

    FramePublisher publisher() {
        return faultyPublisher != null ? faultyPublisher : new VisionPublisher(vision);
    }

    UdpTransport actions() {
        return actions;
    }

    TransportStats actionTraffic() {
        return actions.stats();
    }

    FaultStats frameFaults() {
        return faultyPublisher == null ? FaultStats.ZERO : faultyPublisher.faultStats();
    }

    FaultStats actionFaults() {
        return actionFaults == null ? FaultStats.ZERO : actionFaults.stats();
    }

    /** This team's refusals: signed actions, subscriptions and copies under its secret, actions for the other team. */
    Map<String, Object> refusals() {
        Map<String, Object> m = new LinkedHashMap<>();
        if (authGate != null) {
            m.put("authenticated", authGate.counters());
            // subscriptions not signed for this session: frames only, no robot, no start
            m.put("subscriptions_unauthenticated", vision.unauthenticatedSubscriptions());
            m.put("subscriptions_bad_auth", vision.badSubscriptions());
        }
        if (teamGate != null) {
            m.put("refused_other_team", teamGate.otherTeam());
        }
        m.put("instruction_copies_refused", copies.gate().refusedCounts());
        return m;
    }

    @Override
    public void close() {
        actions.close();
        vision.close();
    }
}
