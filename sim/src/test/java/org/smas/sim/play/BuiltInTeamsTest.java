package org.smas.sim.play;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.StringReader;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;
import org.smas.protocol.ProtocolCodec;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchLogReader;
import org.smas.sim.record.MatchRecorder;
import org.smas.sim.replay.ReplayReport;
import org.smas.sim.replay.ReplayVerifier;
import org.smas.sim.team.TeamRoster;

/** The real in-process teams: deterministic, replayable, and they play a game. */
class BuiltInTeamsTest {
    private static final ProtocolCodec CODEC = new ProtocolCodec();

    private static String record(long seed, double minutes) throws IOException {
        MatchSetup setup = MatchSetup.of(seed, minutes, TeamKind.BASELINE, TeamKind.DMOD);
        StringWriter out = new StringWriter();
        MatchRecorder rec = new MatchRecorder(out, CODEC, new LogHeader(setup, null, "test"));
        Match match = new Match(setup, TeamRoster.of(setup, null));
        while (!match.finished()) {
            match.decide();
            rec.recordTick(match);
            match.advance();
        }
        rec.finish(match);
        return out.toString();
    }

    @Test
    void sameSeedSameLogBytesDifferentSeedDifferentLog() throws IOException {
        String a = record(21, 1);
        assertThat(record(21, 1)).isEqualTo(a);
        assertThat(record(22, 1)).isNotEqualTo(a);
    }

    @Test
    void aBaselineVersusDmodMatchReplaysExactly() throws IOException {
        String log = record(23, 1);
        try (MatchLogReader reader = new MatchLogReader(new StringReader(log))) {
            ReplayReport r = new ReplayVerifier(CODEC, TeamRoster::of).verify(reader, null);
            assertThat(r.matches()).as(r.describe()).isTrue();
            assertThat(r.ticksVerified()).isEqualTo(2400);
        }
    }

    @Test
    void bothTeamsScoreOverSeveralSeededMatches() {
        int west = 0;
        int east = 0;
        for (long seed = 1; seed <= 3; seed++) {
            MatchSetup setup = MatchSetup.of(seed, 10, TeamKind.BASELINE, TeamKind.DMOD);
            Match match = new Match(setup, TeamRoster.of(setup, null));
            match.playToEnd();
            west += match.scoreWest();
            east += match.scoreEast();
            assertThat(match.scoreWest() + match.scoreEast()).as("goals in match %d", seed).isPositive();
        }
        assertThat(west).isPositive();
        assertThat(east).isPositive();
    }
}
