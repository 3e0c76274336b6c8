package org.smas.match;

import java.util.Locale;
import org.smas.match.inproc.InProcessMatch;
import org.smas.match.launch.Installation;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchLauncher;
import org.smas.sim.team.HostedTeams;
import picocli.CommandLine;

/** The two deployments of one match: seven processes over UDP/TCP, or all of it in this JVM. */
public enum MatchEngineKind {
    /** The simulator, the coach and five RCS JVMs over loopback sockets. */
    PROCESSES,
    /** The same code in one JVM and one thread, every message through the protocol codec, no sockets. */
    INPROC;

    public static MatchEngineKind parse(String s) {
        return switch (s.toLowerCase(Locale.ROOT)) {
            case "processes" -> PROCESSES;
            case "inproc" -> INPROC;
            default -> throw new IllegalArgumentException("engine must be inproc or processes, not '" + s + "'");
        };
    }

    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /**
     * Refuses a configuration this engine cannot play, before anything starts: the simulator's and the coach's
     * options are parsed as their processes would parse them, so a bad value fails here, not in a child process.
     */
    public void check(MatchConfig config) {
        // either engine's simulator hosts the TeamBots sides: a team that does not load is refused here too
        checkSetup(config).check();
    }

    /**
     * Refuses what {@link #check} refuses but a hosted team that does not load: for a caller that has loaded each
     * of its teams once for many matches (a league).
     */
    public void checkWithoutLoading(MatchConfig config) {
        checkSetup(config);
    }

    private HostedTeams checkSetup(MatchConfig config) {
        return (this == INPROC ? InProcessMatch.checkSetup(config) : InProcessMatch.checkOptions(config)).hosted();
    }

    /** A runner for this deployment (the processes one prints nothing). */
    public MatchRunner runner() {
        return switch (this) {
            case PROCESSES -> config -> new MatchLauncher(Installation.locate(), line -> { }).play(config);
            case INPROC -> InProcessMatch::play;
        };
    }

    /** Picocli: {@code --engine inproc|processes}. */
    public static final class Converter implements CommandLine.ITypeConverter<MatchEngineKind> {
        @Override
        public MatchEngineKind convert(String value) {
            try {
                return parse(value);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }
}
