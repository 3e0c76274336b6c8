package org.smas.coach;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.smas.coach.formation.Formation;
import org.smas.coach.passes.PassPolicy;
import org.smas.coach.passes.PassRules;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Endpoint;
import org.smas.protocol.Side;
import picocli.CommandLine;

class CoachMainTest {

    private final StringWriter err = new StringWriter();
    private final StringWriter out = new StringWriter();

    private int run(String... args) {
        CommandLine cl = CoachMain.commandLine();
        cl.setErr(new PrintWriter(err, true));
        cl.setOut(new PrintWriter(out, true));
        return cl.execute(args);
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
            "--team|north|expected west or east",
            "--mode|chaotic|expected synchronized or sequential",
            "--vision|localhost|expected HOST:PORT",
            "--sim|host:99999|port out of range",
            "--port|70000|port must be 0..65535",
            "--port|x|'x' is not an int",
            "--hysteresis|-1|hysteresis must be a finite number",
            "--grace-ms|-5|grace period must be",
            "--pass-timeout-frames|0|pass timeout must be",
            "--faults|jitter=3|needs a unit",
            "--faults|dup=-0.1|dup must be a probability",
            "--idle-ms|-1|idle timeout must be",
            "--pass-policy|clever|design, smart or rated",
            "--pass-margin|3|pass margin must be -1.0..2.0 seconds",
            "--pass-margin|NaN|pass margin must be",
            "--pass-line-up|91|pass line-up must be 0.0..90.0 degrees",
            "--pass-line-up|-1|pass line-up must be",
            "--formation|diamond|formation must be design, sweeper, forward or adaptive"})
    void badValuesFailWithExitCode2AndSayWhy(String option, String value, String message) {
        assertThat(run(option, value)).isEqualTo(2);
        assertThat(err.toString()).contains(message);
    }

    @Test
    void unknownOptionIsAUsageError() {
        assertThat(run("--frobnicate")).isEqualTo(2);
        assertThat(err.toString()).contains("Unknown option");
    }

    @Test
    void helpListsTheOptions() {
        assertThat(run("--help")).isZero();
        assertThat(out.toString()).contains("--port", "--bind", "--vision", "--sim", "--team", "--mode",
                "--hysteresis", "--grace-ms", "--secret", "--advertise-host");
    }

    @Test
    void passPolicyDefaultsToRatedAndDesignIsTheDesignsRule() {
        CoachMain main = new CoachMain();
        new CommandLine(main).parseArgs();
        assertThat(main.config().passes().policy()).isEqualTo(PassPolicy.RATED);
        assertThat(main.config().roles().supporters()).isEqualTo(CoachConfig.DEFAULT_SUPPORTERS);
        assertThat(main.config().passes().lineUpDeg()).isEqualTo(PassRules.DEFAULT_LINE_UP_DEG);
        CoachMain loose = new CoachMain();
        new CommandLine(loose).parseArgs("--pass-line-up", "12", "--pass-margin", "0");
        assertThat(loose.config().passes().lineUpDeg()).isEqualTo(12);
        assertThat(loose.config().passes().marginS()).isZero();
        CoachMain design = new CoachMain();
        new CommandLine(design).parseArgs("--pass-policy", "design");
        assertThat(design.config().passes().policy()).isEqualTo(PassPolicy.DESIGN);
    }

    @Test
    void formationDefaultsToTheForwardAndDesignKeepsTheDesignsBackup() {
        CoachMain main = new CoachMain();
        new CommandLine(main).parseArgs();
        assertThat(main.config().roles().formation()).isEqualTo(Formation.ADAPTIVE);
        CoachMain sweeper = new CoachMain();
        new CommandLine(sweeper).parseArgs("--formation", "sweeper");
        assertThat(sweeper.config().roles().formation()).isEqualTo(Formation.SWEEPER);
        CoachMain design = new CoachMain();
        new CommandLine(design).parseArgs("--formation", "DESIGN");
        assertThat(design.config().roles().formation()).isEqualTo(Formation.DESIGN);
    }

    @Test
    void optionsBecomeTheConfiguration() {
        CoachMain main = new CoachMain();
        new CommandLine(main).parseArgs("--port", "0", "--bind", "0.0.0.0", "--vision", "10.0.0.5:41001",
                "--sim", "10.0.0.5:41002", "--team", "EAST", "--mode", "sequential", "--hysteresis", "0",
                "--grace-ms", "500", "--secret", "s3cret-team", "--advertise-host", "10.0.0.9");
        CoachConfig c = main.config();
        assertThat(c.network().port()).isZero();
        assertThat(c.network().bindHost()).isEqualTo("0.0.0.0");
        assertThat(c.network().vision()).isEqualTo(new Endpoint("10.0.0.5", 41001));
        assertThat(c.side()).isEqualTo(Side.EAST);
        assertThat(c.mode()).isEqualTo(CoordinationMode.SEQUENTIAL);
        assertThat(c.roles().hysteresisRadii()).isZero();
        assertThat(c.permits().graceMillis()).isEqualTo(500);
        assertThat(c.permits().secret()).isEqualTo("s3cret-team");
        // not a loopback host: passed on as given
        assertThat(c.network().advertisedVision()).isEqualTo(new Endpoint("10.0.0.5", 41001));
    }

    @Test
    void advertiseHostReplacesLoopbackEndpoints() {
        CoachConfig c = CoachConfig.builder().advertiseHost("192.168.0.7").build();
        assertThat(c.network().advertisedVision()).isEqualTo(new Endpoint("192.168.0.7", 40001));
        assertThat(c.network().advertisedSim()).isEqualTo(new Endpoint("192.168.0.7", 40002));
        assertThat(CoachConfig.builder().build().network().advertisedVision()).isEqualTo(CoachConfig.DEFAULT_VISION);
    }

    @Test
    void aBuilderNeverChanges() {
        CoachConfig.Builder base = CoachConfig.builder().side(Side.EAST);
        CoachConfig.Builder moved = base.port(41000);
        assertThat(base.build().network().port()).isEqualTo(CoachConfig.DEFAULT_PORT);
        assertThat(moved.build().network().port()).isEqualTo(41000);
        assertThat(moved.build().side()).isEqualTo(Side.EAST);
    }
}
