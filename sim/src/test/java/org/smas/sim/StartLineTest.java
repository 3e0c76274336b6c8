package org.smas.sim;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.smas.protocol.Side;
import org.smas.sim.play.TeamKind;

/** The line the simulator logs at the start names each side's team as the record's header does. */
class StartLineTest {

    @Test
    void aSideTheSimulatorHostsIsNamedByItsTeamNotAsRemote() {
        // as --east teambots:smasteams.FastBreak sets up: a remote side whose team the simulator hosts
        SimConfig.Game game = new SimConfig.Game(7, 0.5, 25, ClockMode.LOCKSTEP, TeamKind.REMOTE, TeamKind.REMOTE, null);

        String line = Simulator.startLine(game, side -> side == Side.EAST ? "teambots:smasteams.FastBreak" : null,
                "/127.0.0.1:5000", "/127.0.0.1:5001");

        assertThat(line).isEqualTo("match: remote vs teambots:smasteams.FastBreak, 0.5 min, seed 7, lockstep clock; "
                + "vision UDP /127.0.0.1:5000, actions UDP /127.0.0.1:5001");
    }

    @Test
    void sidesNoTeamIsHostedOnKeepTheSetupsNames() {
        SimConfig.Game game = new SimConfig.Game(3, 1, 25, ClockMode.REALTIME, TeamKind.REMOTE, TeamKind.DMOD, null);

        assertThat(Simulator.startLine(game, side -> null, "v", "a"))
                .startsWith("match: remote vs dmod, 1.0 min, seed 3, realtime clock;");
    }
}
