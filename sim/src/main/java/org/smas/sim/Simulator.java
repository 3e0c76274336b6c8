package org.smas.sim;

import java.io.IOException;
import java.time.Duration;
import java.util.concurrent.atomic.AtomicBoolean;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.ProtocolCodec;
import org.smas.sim.net.VisionPublisher;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchRecorder;
import org.smas.sim.stats.MatchSummary;
import org.smas.sim.team.TeamRoster;
import org.smas.transport.UdpTransport;
import org.smas.vision.VisionOptions;
import org.smas.vision.VisionSystem;

/**
 * A simulator process put together from a {@link SimConfig}: the engine with its teams, the vision system, the
 * action port, the recorder and the summary. Closing it (or a SIGTERM) ends the match, completes the log and
 * writes the summary.
 */
public final class Simulator implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Simulator.class);

    private final SimConfig config;
    private final MatchEngine engine;
    private final VisionSystem vision;
    private final UdpTransport actions;
    private final AtomicBoolean closed = new AtomicBoolean();
    private boolean summaryWritten;

    private Simulator(SimConfig config, MatchEngine engine, VisionSystem vision, UdpTransport actions) {
        this.config = config;
        this.engine = engine;
        this.vision = vision;
        this.actions = actions;
    }

    /** Opens sockets and the log; the match does not run yet. */
    public static Simulator open(SimConfig config) throws IOException {
        EngineSettings settings = config.engineSettings();
        MatchEngine engine = new MatchEngine(settings, TeamRoster.of(settings.setup(), config.fclDir()));
        VisionOptions vo = VisionOptions.defaults().withBind(config.bind(), config.visionPort());
        if (config.extraTarget() != null) {
            vo = vo.withExtraTarget(config.extraTarget(), config.networkInterface());
        }
        VisionSystem vision = VisionSystem.start(vo);
        UdpTransport actions;
        try {
            actions = UdpTransport.bind(config.bind(), config.actionPort(), engine.intake());
        } catch (IOException | RuntimeException e) {
            vision.close();
            throw e;
        }
        engine.publishTo(new VisionPublisher(vision));
        if (config.record() != null) {
            LogHeader header = new LogHeader(settings.setup(),
                    config.fclDir() == null ? null : config.fclDir().toAbsolutePath().toString(), version());
            engine.recordTo(MatchRecorder.open(config.record(), new ProtocolCodec(), header));
        }
        return new Simulator(config, engine, vision, actions);
    }

    public static String version() {
        String v = Simulator.class.getPackage().getImplementationVersion();
        return v != null ? v : "dev";
    }

    public MatchEngine engine() {
        return engine;
    }

    public int visionPort() {
        return vision.localPort();
    }

    /** Counters of the action port (malformed and refused datagrams among them). */
    public org.smas.transport.TransportStats actionTraffic() {
        return actions.stats();
    }

    public int actionPort() {
        return actions.localPort();
    }

    /** Runs the match on the calling thread until it ends, then writes the summary. */
    public void runToEnd() {
        LOG.info("match: {} vs {}, {} min, seed {}, {} clock; vision UDP {}, actions UDP {}",
                config.west().label(), config.east().label(), config.minutes(), config.seed(), config.clock().label(),
                vision.localAddress(), actions.localAddress());
        engine.run();
        writeSummary();
    }

    private synchronized void writeSummary() {
        if (config.summary() == null || summaryWritten) {
            return;
        }
        summaryWritten = true;
        try {
            MatchSummary.write(config.summary(), MatchSummary.of(engine));
        } catch (IOException e) {
            LOG.error("cannot write the summary {}: {}", config.summary(), e.getMessage());
        }
    }

    /** Ends the match, waits for the log to complete, writes the summary (once), closes the sockets. */
    @Override
    public void close() {
        if (!closed.compareAndSet(false, true)) {
            return;
        }
        engine.end();
        try {
            engine.awaitEnd(Duration.ofSeconds(5));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        writeSummary();
        actions.close();
        vision.close();
    }
}
