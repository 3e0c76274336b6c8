package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.match.MatchEngineKind;
import org.smas.match.tournament.SeedRange;
import org.smas.match.tournament.Shard;
import org.smas.match.tournament.TeamOptions;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;

/** The league's real matches: each TeamBots team loaded once, however many fixtures it plays. */
class EngineMatchesTest {
    private static final Path TEAMS = Path.of(System.getProperty("smas.root", ".."), "teambots", "target", "teams");

    @TempDir
    Path tmp;

    private static LeaguePlan plan(MatchEngineKind engine, String... teams) {
        TeamOptions common = new TeamOptions();
        return new LeaguePlan(Stream.of(teams).map(t -> LeagueTeam.parse(t, common)).toList(), SeedRange.parse("1-3"),
                0.5, true, Shard.WHOLE, engine);
    }

    @Test
    void aFixturesCheckDoesNotLoadItsTeamBotsTeamsAgain() throws Exception {
        // the teams' classes are gone once the league has loaded them: loading them again would refuse the fixtures
        Path copy = tmp.resolve("teams");
        for (MatchEngineKind engine : MatchEngineKind.values()) {
            LeaguePlan plan = plan(engine, "dmod", "teambots:smasteams.FastBreak", "teambots:smasteams.ManMarking");
            copyTree(TEAMS, copy);
            try (TeamPath path = TeamPath.parse(copy.toString())) {
                EngineMatches matches = new EngineMatches(engine, config -> {
                    throw new AssertionError("nothing is played here");
                }, plan.teams(), path, c -> c);
                deleteTree(copy);
                Files.createDirectories(copy);
                assertThat(plan.pairings()).isNotEmpty();
                plan.pairings().forEach(matches::check);
            }
        }
    }

    @Test
    void aTeamThatDoesNotLoadIsRefusedOnceBeforeAnyFixture() throws Exception {
        LeaguePlan plan = plan(MatchEngineKind.INPROC, "dmod", "teambots:smasteams.NoSuchTeam");
        try (TeamPath path = TeamPath.parse(TEAMS.toString())) {
            assertThatThrownBy(() -> new EngineMatches(MatchEngineKind.INPROC, config -> null, plan.teams(), path,
                    c -> c)).isInstanceOf(TeamRefused.class).hasMessageContaining("smasteams.NoSuchTeam");
        }
        assertThatThrownBy(() -> new EngineMatches(MatchEngineKind.INPROC, config -> null, plan.teams(), null, c -> c))
                .hasMessageContaining("needs --team-path");
    }

    private static void copyTree(Path from, Path to) throws Exception {
        assertThat(from.resolve("smasteams")).as("the teambots module's teams are built").isDirectory();
        try (Stream<Path> files = Files.walk(from)) {
            for (Path f : files.toList()) {
                Path t = to.resolve(from.relativize(f).toString());
                if (Files.isDirectory(f)) {
                    Files.createDirectories(t);
                } else {
                    Files.copy(f, t, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
                }
            }
        }
    }

    private static void deleteTree(Path dir) throws Exception {
        try (Stream<Path> files = Files.walk(dir)) {
            for (Path f : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(f);
            }
        }
    }
}
