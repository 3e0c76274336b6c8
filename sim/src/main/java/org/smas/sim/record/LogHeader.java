package org.smas.sim.record;

import java.io.IOException;
import java.io.Writer;
import java.util.LinkedHashMap;
import java.util.Map;
import org.smas.sim.ClockMode;
import org.smas.protocol.Side;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Roster;
import org.smas.sim.play.TeamKind;

/**
 * The header of a match log: {@code # smas-log 1} then {@code # key=value} lines. Holds what a replay needs
 * (seed, length, step, teams, clock, rule files) and the versions that wrote it.
 *
 * @param setup   the match as set up
 * @param fclDir  the directory of the fuzzy rule files, or {@code null} for the bundled ones
 * @param version the simulator version that wrote the log
 * @param westTeam the team that played a side the setup calls remote inside the simulator ({@code teambots:CLASS}),
 *                 or {@code null}: written as {@code west_team}, so a record names it; likewise {@code eastTeam}
 */
public record LogHeader(MatchSetup setup, String fclDir, String version, String westTeam, String eastTeam) {

    /** A header whose sides are what the setup says (no team hosted inside the simulator). */
    public LogHeader(MatchSetup setup, String fclDir, String version) {
        this(setup, fclDir, version, null, null);
    }

    /** The header of a match played by {@code roster}, which names the teams it hosts. */
    public static LogHeader of(MatchSetup setup, String fclDir, String version, Roster roster) {
        return new LogHeader(setup, fclDir, version, roster.hostedTeam(Side.WEST), roster.hostedTeam(Side.EAST));
    }

    public static final String MAGIC = "# smas-log 1";
    public static final String END_PREFIX = "# end";

    /** Writes the header lines. */
    public void writeTo(Writer out) throws IOException {
        out.write(MAGIC);
        out.write('\n');
        for (Map.Entry<String, String> e : fields().entrySet()) {
            out.write("# " + e.getKey() + "=" + e.getValue() + "\n");
        }
    }

    private Map<String, String> fields() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("seed", Long.toString(setup.seed()));
        m.put("minutes", Double.toString(setup.minutes()));
        m.put("tick_ms", Integer.toString(setup.tickMs()));
        m.put("west", setup.west().label());
        m.put("east", setup.east().label());
        if (westTeam != null) {
            m.put("west_team", westTeam);
        }
        if (eastTeam != null) {
            m.put("east_team", eastTeam);
        }
        m.put("clock", ClockMode.of(setup).label());
        m.put("fcl", fclDir == null ? "bundled" : fclDir);
        m.put("version", version);
        m.put("protocol", "1");
        return m;
    }

    /** Parses the {@code key=value} lines that followed the magic line. */
    public static LogHeader parse(Map<String, String> fields) {
        try {
            long seed = Long.parseLong(require(fields, "seed"));
            double minutes = Double.parseDouble(require(fields, "minutes"));
            int tickMs = Integer.parseInt(require(fields, "tick_ms"));
            TeamKind west = TeamKind.parse(require(fields, "west"));
            TeamKind east = TeamKind.parse(require(fields, "east"));
            ClockMode clock = ClockMode.parse(require(fields, "clock"));
            String fcl = fields.getOrDefault("fcl", "bundled");
            return new LogHeader(new MatchSetup(seed, minutes, tickMs, west, east, clock == ClockMode.LOCKSTEP),
                    fcl.equals("bundled") ? null : fcl, fields.getOrDefault("version", "unknown"),
                    fields.get("west_team"), fields.get("east_team"));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("bad number in log header: " + e.getMessage(), e);
        }
    }

    private static String require(Map<String, String> fields, String key) {
        String v = fields.get(key);
        if (v == null) {
            throw new IllegalArgumentException("log header lacks '" + key + "'");
        }
        return v;
    }
}
