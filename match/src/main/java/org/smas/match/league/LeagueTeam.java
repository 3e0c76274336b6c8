package org.smas.match.league;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Locale;
import org.smas.match.tournament.TeamOptions;
import org.smas.match.tournament.TeamSpec;
import org.smas.sim.play.TeamKind;

/**
 * One team of a league, as the user names it: {@code coached[:options]}, {@code baseline}, {@code dmod} (each
 * read as a tournament's {@link TeamSpec}, with the league's common options under its own) or
 * {@code teambots:CLASS} (a TeamBots team from {@code --team-path}).
 *
 * @param label         the team's name in every table
 * @param spec          the built-in team and its options; null for a TeamBots team
 * @param teamBotsClass the TeamBots control-system class; null for a built-in team
 */
record LeagueTeam(String label, TeamSpec spec, String teamBotsClass) {
    private static final String TEAMBOTS = "teambots:";

    public LeagueTeam {
        if ((spec == null) == (teamBotsClass == null)) {
            throw new IllegalArgumentException("a league team is built in or a TeamBots team");
        }
    }

    public static LeagueTeam parse(String text, TeamOptions common) {
        String s = text == null ? "" : text.trim();
        if (s.startsWith(TEAMBOTS)) {
            String cls = s.substring(TEAMBOTS.length()).trim();
            if (cls.isEmpty() || cls.contains(" ")) {
                throw new IllegalArgumentException("a TeamBots team is teambots:CLASS, not '" + s + "'");
            }
            return new LeagueTeam(TEAMBOTS + cls, null, cls);
        }
        TeamSpec spec = TeamSpec.parse(s, common);
        return new LeagueTeam(spec.label(), spec, null);
    }

    public boolean teamBots() {
        return teamBotsClass != null;
    }

    /** {@code coached}, {@code baseline}, {@code dmod} or {@code teambots}: who plays, whatever the options. */
    public String kind() {
        if (teamBots()) {
            return "teambots";
        }
        return spec.west() == TeamKind.REMOTE ? "coached" : spec.west().label();
    }

    /** Whether the team plays with options of its own beyond the league's common ones. */
    public boolean hasOwnOptions() {
        return !label.equals(kind()) && !teamBots();
    }

    /** The label as a file name: {@code teambots:smasteams.FastBreak} → {@code teambots-smasteams.fastbreak}. */
    public String slug() {
        if (teamBots()) {
            return "teambots-" + teamBotsClass.toLowerCase(Locale.ROOT).replaceAll("[^a-z0-9.]+", "-");
        }
        return spec.slug();
    }

    public ObjectNode toJson() {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("label", label);
        if (teamBots()) {
            n.put("teambots_class", teamBotsClass);
        } else {
            n.set("spec", spec.toJson());
        }
        return n;
    }

    public static LeagueTeam fromJson(JsonNode n) {
        return n.hasNonNull("teambots_class")
                ? new LeagueTeam(n.path("label").asText(), null, n.get("teambots_class").asText())
                : new LeagueTeam(n.path("label").asText(), TeamSpec.fromJson(n.path("spec")), null);
    }

    @Override
    public String toString() {
        return label;
    }
}
