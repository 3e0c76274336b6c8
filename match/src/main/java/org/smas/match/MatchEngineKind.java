package org.smas.match;

import java.util.Locale;
import org.smas.match.inproc.InProcessMatch;
import org.smas.match.inproc.TeamBotsSides;
import org.smas.match.launch.Installation;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchLauncher;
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
        if (this == INPROC) {
            InProcessMatch.check(config);
        } else {
            InProcessMatch.checkOptions(config);
            if (!config.teamBotsSides().isEmpty()) {
                TeamBotsSides.check(config); // the simulator process hosts it: refused here, before anything starts
            }
        }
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
