package org.smas.teambots.host;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.Side;
import org.smas.sim.play.TeamKind;
import org.smas.sim.record.DisplayLine;
import org.smas.sim.record.MatchLogReader;
import org.smas.sim.replay.RecordedMatch;
import org.smas.sim.replay.ReplayReport;
import org.smas.sim.replay.ReplayVerifier;
import org.smas.sim.team.TeamRoster;
import org.smas.teambots.Teams;

/** A team's {@code setDisplayString} labels go on the match record and come back in its replay. */
class DisplayStringsTest {
    @TempDir
    Path dir;

    @Test
    void aTeamsLabelsAreRecordedAsTheyChangeAndTheReplayShowsThem() throws Exception {
        Path log = dir.resolve("mm.log");
        new TeamBotsMatch(Teams.own(Teams.MAN_MARKING), Side.EAST, TeamKind.DMOD, 5, 0.2).play(log);
        var lines = Files.readAllLines(log).stream().filter(DisplayLine::isOne).map(DisplayLine::parse).toList();
        // the keeper says so from its first step; no label is repeated unchanged; only the team's robots (11-15)
        DisplayLine keeper = lines.stream().filter(d -> d.text().equals("keeper")).findFirst().orElseThrow();
        assertThat(keeper.tick()).isZero();
        assertThat(lines).allMatch(d -> d.robotId() >= 11 && d.robotId() <= 15).noneMatch(d -> d.text().equals("blank"));
        assertThat(lines.stream().map(d -> d.tick() + " " + d.robotId()).distinct().count()).isEqualTo(lines.size());
        try (MatchLogReader reader = MatchLogReader.open(log)) {
            ReplayReport report = new ReplayVerifier(new ProtocolCodec(), TeamRoster::of).verify(reader, null);
            assertThat(report.divergence()).as(report.describe()).isNull();
        }
        RecordedMatch m = RecordedMatch.load(log);
        assertThat(m.snapshot(1).robot(keeper.robotId()).displayString()).isEqualTo("keeper");
        assertThat(m.snapshot(1).robot(6).displayString()).isEmpty();
    }
}
