package org.smas.sim;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.smas.protocol.Side;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RelayedPilot;
import org.smas.sim.play.Roster;
import org.smas.sim.play.TeamKind;

/** The line the simulator logs at the start names each side's team as the record's header does. */
class StartLineTest {

    /** A roster that hosts {@code east} on the east side (as {@code --east teambots:CLASS} does), nothing west. */
    private static Roster hostingEast(String east) {
        return new Roster() {
            @Override
            public Pilot apply(int robotId) {
                return null;
            }

            @Override
            public RelayedPilot relayed(int robotId) {
                return null;
            }

            @Override
            public String hostedTeam(Side side) {
                return side == Side.EAST ? east : null;
            }
        };
    }

    @Test
    void aSideTheSimulatorHostsIsNamedByItsTeamNotAsRemote() {
        SimConfig.Game game = new SimConfig.Game(7, 0.5, 25, ClockMode.LOCKSTEP, TeamKind.REMOTE, TeamKind.REMOTE, null);

        String line = Simulator.startLine(game, hostingEast("teambots:smasteams.FastBreak"), "/127.0.0.1:5000",
                "/127.0.0.1:5001");

        assertThat(line).isEqualTo("match: remote vs teambots:smasteams.FastBreak, 0.5 min, seed 7, lockstep clock; "
                + "vision UDP /127.0.0.1:5000, actions UDP /127.0.0.1:5001");
    }

    @Test
    void sidesNoTeamIsHostedOnKeepTheSetupsNames() {
        SimConfig.Game game = new SimConfig.Game(3, 1, 25, ClockMode.REALTIME, TeamKind.REMOTE, TeamKind.DMOD, null);

        assertThat(Simulator.startLine(game, hostingEast(null), "v", "a"))
                .startsWith("match: remote vs dmod, 1.0 min, seed 3, realtime clock;");
    }
}
