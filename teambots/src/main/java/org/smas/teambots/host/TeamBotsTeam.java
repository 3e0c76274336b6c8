package org.smas.teambots.host;

import EDU.gatech.cc.is.abstractrobot.ControlSystemS;
import java.io.PrintStream;
import java.lang.reflect.Method;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.Consumer;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.teambots.load.LinkageCheck;
import org.smas.teambots.load.SideLoader;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;
import org.smas.teambots.load.TeamRuntime;

/**
 * A TeamBots team ({@code teambots:CLASS} with a team path), checked before it plays: every class and member
 * it references must exist in the team path, our TeamBots API or the JDK, and the class must be a
 * {@code ControlSystemS} with a public no-argument constructor. {@link #newRobots} then gives each side of a
 * match a fresh class loader, so a team's static fields are never shared between the two sides or two matches.
 */
public final class TeamBotsTeam {
    /** Salts that keep the two sides' random streams apart for the same match seed. */
    private static final long[] SIDE_SALT = {0x5EEDL, 0xE457L};

    private final TeamPath path;
    private final String className;

    private TeamBotsTeam(TeamPath path, String className) {
        this.path = path;
        this.className = className;
    }

    /** Checks {@code className} on {@code path}; refused with every missing name. */
    public static TeamBotsTeam load(TeamPath path, String className) throws TeamRefused {
        TeamBotsTeam team = new TeamBotsTeam(path, className);
        List<String> missing = LinkageCheck.missing(new SideLoader(path, "check"), className);
        if (!missing.isEmpty()) {
            throw new TeamRefused(className, missing);
        }
        team.create(new SideLoader(path, "check"));
        return team;
    }

    /** The prefix of a TeamBots team on a side: {@code teambots:CLASS}. */
    public static final String SPEC_PREFIX = "teambots:";

    /** Whether a side's team spec names a TeamBots team. */
    public static boolean isSpec(String spec) {
        return spec != null && spec.startsWith(SPEC_PREFIX);
    }

    /** Loads the team of a side's spec {@code teambots:CLASS} from {@code path}. */
    public static TeamBotsTeam fromSpec(String spec, TeamPath path) throws TeamRefused {
        if (!isSpec(spec) || spec.length() == SPEC_PREFIX.length()) {
            throw new IllegalArgumentException("a TeamBots team is teambots:CLASS, got '" + spec + "'");
        }
        if (path == null) {
            throw new IllegalArgumentException(spec + " needs --team-path");
        }
        return load(path, spec.substring(SPEC_PREFIX.length()));
    }

    public String className() {
        return className;
    }

    /** Where the team's classes are. */
    public TeamPath path() {
        return path;
    }

    /** The team's name in match and league tables. */
    public String label() {
        return SPEC_PREFIX + className;
    }

    /**
     * The team for one side of a match, or some of the side's robots only ({@code robotIds}; an RCS plays one): a
     * new class loader, a control system for each robot played (none for the others), the team's unseeded
     * randomness drawn from a stream of {@code matchSeed}, its console lines to {@code console}. Each robot's
     * {@code init} seed is the one it gets in the whole side; the team's {@code Math.random()} stream is the side's
     * when all five play here, else one of its own for these robots (salted with the first robot's id), since the
     * five-robot stream interleaves every robot's draws.
     */
    public TeamBotsSide newRobots(Side side, int[] robotIds, long matchSeed, int tickMs, Consumer<String> console)
            throws TeamRefused {
        SideLoader loader = new SideLoader(path, "teambots-" + side.name().toLowerCase(java.util.Locale.ROOT));
        long seed = new SplittableRandom(matchSeed ^ SIDE_SALT[side.ordinal()]).nextLong();
        long streamSeed = robotIds.length == ObjectIds.TEAM_SIZE ? seed
                : new SplittableRandom(seed ^ robotIds[0]).nextLong();
        configureRuntime(loader, streamSeed, ConsoleLines.to(console));
        ControlSystemS[] controls = new ControlSystemS[ObjectIds.TEAM_SIZE];
        for (int id : robotIds) {
            if (!ObjectIds.isRobot(id) || ObjectIds.sideOf(id) != side) {
                throw new IllegalArgumentException("robot " + id + " does not play " + side);
            }
            controls[id - ObjectIds.firstId(side)] = create(loader);
        }
        return new TeamBotsSide(side, controls, tickMs, seed, console);
    }

    private ControlSystemS create(SideLoader loader) throws TeamRefused {
        try {
            Class<?> c = Class.forName(className, true, loader);
            if (!ControlSystemS.class.isAssignableFrom(c)) {
                throw new TeamRefused(className, List.of("class " + className + " is not a ControlSystemS"));
            }
            return (ControlSystemS) c.getConstructor().newInstance();
        } catch (ReflectiveOperationException | LinkageError | RuntimeException e) {
            Throwable cause = e.getCause() != null ? e.getCause() : e;
            throw new TeamRefused(className, List.of("cannot create " + className + ": " + cause));
        }
    }

    /** Points the loader's own {@link TeamRuntime} at the side's console and random stream. */
    private static void configureRuntime(SideLoader loader, long seed, PrintStream console) {
        try {
            Class<?> runtime = loader.loadClass(TeamRuntime.class.getName());
            runtime.getField("out").set(null, console);
            runtime.getField("err").set(null, console);
            Method seedMethod = runtime.getMethod("seed", long.class);
            seedMethod.invoke(null, seed);
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot set up the team runtime", e);
        }
    }

    @Override
    public String toString() {
        return label() + " from " + path;
    }
}
