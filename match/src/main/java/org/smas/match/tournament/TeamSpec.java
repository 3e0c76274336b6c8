package org.smas.match.tournament;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Side;
import org.smas.sim.play.TeamKind;
import org.smas.transport.fault.FaultSpec;
import picocli.CommandLine;

/**
 * One west team of a tournament and the options it plays with.
 *
 * <p>Written as {@code TEAM} ({@code coached}, {@code baseline} or {@code dmod}) optionally followed by that
 * side's own options, either after spaces ({@code "coached --pass-policy smart"}, quoted as one argument) or
 * after a colon ({@code coached:--hysteresis=1000}). The side's options are those of {@link TeamOptions} and
 * override the tournament's common ones; coach options need the coached team.
 *
 * @param label     the team as written, words joined by single spaces (names it in every table)
 * @param west      MatchConfig's west: {@code remote} (coached), {@code baseline} or {@code dmod}
 * @param coachArgs the coach options, as on {@code smas coach}'s command line
 */
public record TeamSpec(String label, TeamKind west, CoordinationMode mode, Path fclDir, String faults, long faultsSeed,
                       List<String> coachArgs) {

    /** The teams a tournament's side can be, as the user names them. */
    public static final List<String> TEAMS = SideSetup.TEAMS;
    /** Coach flags that take one value and that a side's own value replaces. */
    private static final Set<String> SINGLE_VALUED = Set.of("--pass-policy", "--pass-margin", "--pass-line-up",
            "--goalie-swap", "--hysteresis", "--pass-timeout-frames", "--pass-cooldown-frames");

    public TeamSpec {
        Objects.requireNonNull(label);
        Objects.requireNonNull(west);
        Objects.requireNonNull(mode);
        coachArgs = List.copyOf(coachArgs);
    }

    /** {@code coached} (or {@code remote}) is the coached team; the uncoached teams keep their names. */
    public static TeamKind westOf(String team) {
        if (team.equals(SideSetup.TEAMBOTS)) {
            throw new IllegalArgumentException("a TeamBots team plays a tournament as the opponent only for now "
                    + "(--east teambots:CLASS, or --west with --side east)");
        }
        return SideSetup.kindOf(team);
    }

    /** A team as written on the command line ({@link SideSetup.Written}), with the tournament's common options under its own. */
    public static TeamSpec parse(String text, TeamOptions common) {
        SideSetup.Written w = SideSetup.Written.of(text);
        TeamKind west = westOf(w.team());
        TeamOptions own = new TeamOptions();
        if (!w.options().isEmpty()) {
            try {
                new CommandLine(own).parseArgs(w.options().toArray(String[]::new));
            } catch (CommandLine.ParameterException e) {
                throw new IllegalArgumentException("team '" + w.text() + "': " + e.getMessage());
            }
        }
        String name = west == TeamKind.REMOTE ? "coached" : w.team();
        String label = w.options().isEmpty() ? name : name + " " + String.join(" ", w.options());
        return combine(label, west, common, own);
    }

    static TeamSpec combine(String label, TeamKind west, TeamOptions common, TeamOptions own) {
        boolean coached = west == TeamKind.REMOTE;
        if (!coached && own.hasCoachOptions()) {
            throw new IllegalArgumentException("team '" + label + "': coach options need the coached team");
        }
        CoordinationMode mode = CoordinationMode.parse(own.mode != null ? own.mode
                : common.mode != null ? common.mode : CoordinationMode.SYNCHRONIZED.label());
        Path fcl = own.fclDir != null ? own.fclDir : common.fclDir;
        String faults = own.faults != null ? own.faults : common.faults;
        if (faults != null) {
            FaultSpec.parse(faults); // a bad spec fails before any match starts
        }
        long faultsSeed = own.faultsSeed != null ? own.faultsSeed : common.faultsSeed != null ? common.faultsSeed : 1;
        List<String> coachArgs = coached ? overlay(common.coach.args(), own.coach.args()) : List.of();
        checkCoachArgs(label, coachArgs);
        return new TeamSpec(label, west, mode, fcl, faults, faultsSeed, coachArgs);
    }

    /** The common coach words, without the single-valued flags the side sets itself, then the side's words. */
    static List<String> overlay(List<String> common, List<String> own) {
        List<String> out = new ArrayList<>();
        for (int i = 0; i < common.size(); i++) {
            String w = common.get(i);
            if (SINGLE_VALUED.contains(w) && i + 1 < common.size()) {
                if (!own.contains(w)) {
                    out.add(w);
                    out.add(common.get(i + 1));
                }
                i++;
            } else {
                out.add(w);
            }
        }
        out.addAll(own);
        return out;
    }

    private static void checkCoachArgs(String label, List<String> args) {
        SideSetup.checkCoachArgs(label, args);
    }

    /** True when both play the same way, whatever their labels say. */
    public boolean sameTeamAs(TeamSpec o) {
        return west == o.west && mode == o.mode && Objects.equals(fclDir, o.fclDir)
                && Objects.equals(faults, o.faults) && (faults == null || faultsSeed == o.faultsSeed)
                && coachArgs.equals(o.coachArgs);
    }

    /** The label as a folder and file name: {@code coached --pass-policy smart} → {@code coached_pass-policy_smart}. */
    public String slug() {
        StringBuilder b = new StringBuilder();
        for (String w : label.split("\\s+")) {
            String part = w.replaceFirst("^-+", "").toLowerCase(Locale.ROOT).replaceAll("[^a-z0-9.-]+", "-");
            if (!part.isEmpty()) {
                if (b.length() > 0) {
                    b.append('_');
                }
                b.append(part);
            }
        }
        return b.toString();
    }

    /** This team's fields of a match configuration, the team playing west. */
    public MatchConfig.Builder apply(MatchConfig.Builder b) {
        return apply(b, Side.WEST);
    }

    /** This team's fields of a match configuration, the team playing {@code on}. */
    public MatchConfig.Builder apply(MatchConfig.Builder b, Side on) {
        SideSetup side = SideSetup.of(west).withMode(mode);
        SideSetup team = side.coached() ? side.withCoachArgs(coachArgs) : side;
        return (on == Side.WEST ? b.west(team) : b.east(team)).fclDir(fclDir).faults(faults).faultsSeed(faultsSeed);
    }

    public ObjectNode toJson() {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("label", label);
        n.put("west", west.label());
        n.put("mode", mode.label());
        if (fclDir != null) {
            n.put("fcl_dir", fclDir.toString());
        } else {
            n.putNull("fcl_dir");
        }
        if (faults != null) {
            n.put("faults", faults);
        } else {
            n.putNull("faults");
        }
        n.put("faults_seed", faultsSeed);
        coachArgs.forEach(n.putArray("coach_args")::add);
        return n;
    }

    public static TeamSpec fromJson(JsonNode n) {
        List<String> args = new ArrayList<>();
        n.path("coach_args").forEach(a -> args.add(a.asText()));
        return new TeamSpec(n.path("label").asText(), TeamKind.parse(n.path("west").asText()),
                CoordinationMode.parse(n.path("mode").asText()),
                n.path("fcl_dir").isTextual() ? Path.of(n.get("fcl_dir").asText()) : null,
                n.path("faults").isTextual() ? n.get("faults").asText() : null, n.path("faults_seed").asLong(1), args);
    }
}
