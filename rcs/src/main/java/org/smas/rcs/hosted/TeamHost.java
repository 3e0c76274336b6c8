package org.smas.rcs.hosted;

import java.util.List;
import java.util.Locale;
import java.util.ServiceLoader;
import java.util.function.Consumer;
import org.smas.protocol.Side;

/**
 * Plays teams written outside SMAS, named {@code KIND:CLASS} on a command line ({@code teambots:CLASS}). Found with
 * {@link ServiceLoader}: the {@code teambots} module provides the TeamBots host, so the simulator and the RCS,
 * which it depends on, play TeamBots teams whenever it is on the class path (smas-teambots.jar, smas-ui.jar,
 * smas-match.jar) without depending on it.
 */
public interface TeamHost {

    /** The kind of team hosted, the part before the colon: {@code teambots}. */
    String kind();

    /**
     * Loads the team {@code className} from {@code teamPath} and checks it can play (every class and member it
     * needs exists), before anything starts.
     *
     * @throws IllegalArgumentException naming the team and every missing name
     */
    void check(String className, String teamPath);

    /**
     * The team's robots {@code robotIds} (all of {@code side}), loaded afresh, the team's randomness drawn from a
     * stream of {@code seed}, its console lines to {@code console}.
     *
     * @throws IllegalArgumentException when the team cannot be loaded
     */
    HostedRobots host(String className, String teamPath, Side side, int[] robotIds, long seed, int tickMs,
                      Consumer<String> console);

    /** A team as written: {@code KIND:CLASS}. */
    record Spec(String kind, String className) {
        /** {@code text} as a hosted team's spec, or {@code null} when it has no {@code KIND:} prefix. */
        public static Spec parse(String text) {
            String t = text == null ? "" : text.trim();
            int colon = t.indexOf(':');
            if (colon <= 0 || t.startsWith("coached") || t.startsWith("remote")) {
                return null;
            }
            String cls = t.substring(colon + 1).trim();
            if (cls.isEmpty() || cls.chars().anyMatch(Character::isWhitespace)) {
                throw new IllegalArgumentException("a hosted team is KIND:CLASS, got '" + t + "'");
            }
            return new Spec(t.substring(0, colon).toLowerCase(Locale.ROOT), cls);
        }

        @Override
        public String toString() {
            return kind + ":" + className;
        }
    }

    /**
     * The host of {@code spec}'s kind on the class path.
     *
     * @throws IllegalArgumentException when none is (the jar run lacks the module that hosts such teams)
     */
    static TeamHost of(Spec spec) {
        List<TeamHost> hosts = ServiceLoader.load(TeamHost.class).stream().map(ServiceLoader.Provider::get)
                .filter(h -> h.kind().equals(spec.kind())).toList();
        if (hosts.isEmpty()) {
            throw new IllegalArgumentException(spec + ": no host for " + spec.kind() + " teams on this class path "
                    + "(the teambots module plays them: run scripts/smas, or java -cp smas-teambots.jar)");
        }
        return hosts.get(0);
    }
}
