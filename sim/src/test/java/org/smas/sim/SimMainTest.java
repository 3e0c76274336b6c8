package org.smas.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

class SimMainTest {

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "--minutes 0 | --minutes must be a positive number",
        "--minutes -3 | --minutes must be a positive number",
        "--clock fast | clock must be realtime or lockstep",
        "--west robots | --west: team must be remote, baseline or dmod",
        "--east teambots:smasteams.FastBreak | no host for teambots teams on this class path",
        "--east teambots: | --east: a hosted team is KIND:CLASS",
        "--vision-port 70000 | --vision-port must be 0..65535",
        "--vision-port 5000 --action-port 5000 | must differ",
        "--broadcast nohostport | --broadcast: expected HOST:PORT",
        "--failsafe-ms 0 | --failsafe-ms must be positive",
        "--lockstep-timeout-ms -1 | --lockstep-timeout-ms must be positive",
        "--fcl-dir /does/not/exist | is not a directory",
        "--interface eth0 | --interface only applies",
        "--broadcast 10.0.0.255:4000 --multicast 239.1.2.3:4000 | not both",
        "--faults lose=0.2 | unknown key 'lose'",
        "--faults loss=2 | loss must be a probability",
        "--faults delay=5 | needs a unit",
        "--control-hold-ms 0 | --control-hold-ms must be positive",
    })
    void badValuesFailAtStartWithAClearMessage(String args, String message) {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream old = System.err;
        int rc;
        try {
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            rc = new CommandLine(new SimMain()).execute(args.trim().split("\\s+"));
        } finally {
            System.setErr(old);
        }
        assertThat(rc).isNotZero();
        assertThat(err.toString(StandardCharsets.UTF_8)).contains(message);
    }

    @Test
    void theCoachedTeamMayPlayEitherSide() {
        SimMain m = new SimMain();
        new CommandLine(m).parseArgs("--west", "dmod", "--east", "coached");
        assertThat(m.config().game().east()).isEqualTo(org.smas.sim.play.TeamKind.REMOTE);
        assertThat(m.config().game().west()).isEqualTo(org.smas.sim.play.TeamKind.DMOD);
    }

    @Test
    void multicastMustBeAGroupAndTheInterfaceMustExist() {
        SimMain m = new SimMain();
        new CommandLine(m).parseArgs("--multicast", "127.0.0.1:4000");
        assertThatThrownBy(() -> m.config().extraTarget()).hasMessageContaining("not a multicast group");
        SimMain n = new SimMain();
        new CommandLine(n).parseArgs("--multicast", "239.1.2.3:4000", "--interface", "no-such-nic0");
        assertThatThrownBy(() -> n.config().networkInterface()).hasMessageContaining("no such network interface");
    }

    @Test
    void helpListsTheOptions() {
        String usage = new CommandLine(new SimMain()).getUsageMessage();
        assertThat(usage).contains("--headless", "--seed", "--minutes", "--clock", "--west", "--east", "--bind",
                "--vision-port", "--action-port", "--broadcast", "--multicast", "--interface", "--record", "--summary",
                "--failsafe-ms", "--lockstep-timeout-ms", "--fcl-dir", "--tick-ms", "--start-when");
    }
}
