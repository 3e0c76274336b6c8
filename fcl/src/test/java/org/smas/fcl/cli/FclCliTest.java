package org.smas.fcl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.fcl.ReferenceData;

import picocli.CommandLine;

/** The {@code smas fcl} command line: outputs, exit codes and messages. */
class FclCliTest {

    record Run(int code, String out, String err) {
    }

    private static Path ref;

    @BeforeAll
    static void headless() {
        System.setProperty("java.awt.headless", "true");
        ref = ReferenceData.fis();
    }

    private static Run run(String... args) {
        CommandLine cl = FclCli.commandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new Run(code, out.toString(), err.toString());
    }

    private static String file(String name) {
        return ref.resolve(name).toString();
    }

    @Test
    void evalPrintsOneLinePerOutput() {
        Run r = run("eval", file("avoidCollision.fcl"), "--mode", "jfl", "distance=0", "angle=0");
        assertThat(r.code()).isZero();
        // the first row of avoidCollision_jfl.csv
        assertThat(r.out().lines()).containsExactly("turn=59.9996953125", "speed=0.2000006993006994");
        Run exact = run("eval", file("ballPassing.fcl"), "--block", "AngleControl", "distance=4", "angle=30");
        assertThat(exact.out().strip()).isEqualTo("turn=" + 150.0 / 7);
    }

    @Test
    void evalCsvAppendsOutputColumnsAtFullPrecision(@TempDir Path dir) throws Exception {
        List<String> ref = Files.readAllLines(FclCliTest.ref.resolve("avoidCollision_jfl.csv"));
        StringBuilder in = new StringBuilder("angle,note,distance\n");
        for (String line : ref.subList(1, 200)) {
            String[] p = line.split(",");
            in.append(p[1]).append(",x,").append(p[0]).append('\n');
        }
        Path csv = dir.resolve("in.csv");
        Files.writeString(csv, in);
        Run r = run("eval", file("avoidCollision.fcl"), "--mode", "JFL", "--csv", csv.toString());
        assertThat(r.code()).isZero();
        List<String> lines = r.out().lines().toList();
        assertThat(lines.get(0)).isEqualTo("angle,note,distance,turn,speed");
        for (int i = 1; i < 200; i++) {
            String[] p = ref.get(i).split(",");
            assertThat(lines.get(i)).isEqualTo(p[1] + ",x," + p[0] + "," + p[2] + "," + p[3]);
        }
    }

    @Test
    void checkPrintsVariablesTermsRulesAndProblems() {
        Run r = run("check", file("avoidCollision.fcl"));
        assertThat(r.code()).isZero();
        assertThat(r.out()).contains("FUNCTION_BLOCK avoidCollision", "  input distance",
                "    near := (0, 1) (1, 0)", "  output speed  universe [0.1, 1]  METHOD COG  ACCU MAX  DEFAULT 1",
                "  rules (18)", "   RULEBLOCK No2: AND MIN, OR MAX, ACT MIN", "    No2 RULE 9: IF distance IS veryFar AND angle IS large THEN speed IS fastSpeed",
                "problems: none");
    }

    @Test
    void checkReportsErrorsAndWarnings(@TempDir Path dir) throws Exception {
        Path bad = dir.resolve("bad.fcl");
        Files.writeString(bad, "FUNCTION_BLOCK b\nVAR_INPUT x : REAL\nEND_VAR\n");
        Run r = run("check", bad.toString());
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.err()).contains(bad + ":3:1: expected ';' after the declaration of x, found 'END_VAR'");

        Path warn = dir.resolve("warn.fcl");
        Files.writeString(warn, """
                FUNCTION_BLOCK w
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM t := (0, 1); END_FUZZIFY
                DEFUZZIFY y TERM u := trian 0 1 2; METHOD : COG; END_DEFUZZIFY
                RULEBLOCK r RULE 1 : IF x IS t THEN y IS u; END_RULEBLOCK
                END_FUNCTION_BLOCK
                """);
        Run w = run("check", warn.toString());
        assertThat(w.code()).isZero();
        assertThat(w.out()).contains("warning: " + warn + ":5:11: no ACCU for y", "problems: 1 warning(s)");
    }

    @Test
    void explainPrintsEveryRulesDegree() {
        Run r = run("explain", file("avoidCollision.fcl"), "distance=1.5", "angle=17");
        assertThat(r.code()).isZero();
        // far(1.5) = (1.5 − 0.5)/1.5 = 2/3, small(17) = 0.5, medium(17) = 0.5
        assertThat(r.out()).contains("* No1 RULE 4 : 0.5   IF distance IS far AND angle IS small THEN turn IS sharpTurn",
                "  No1 RULE 1 : 0.0   IF distance IS near AND angle IS small THEN turn IS verySharpTurn",
                "far=0.6666666666666666");
        assertThat(r.out().lines().filter(l -> l.startsWith("* "))).hasSize(4);
    }

    @Test
    void chartWritesAPngPerVariable(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("charts");
        Run r = run("chart", file("avoidCollision.fcl"), "--out", out.toString());
        assertThat(r.code()).isZero();
        for (String v : List.of("distance", "angle", "turn", "speed")) {
            Path png = out.resolve("avoidCollision_" + v + ".png");
            byte[] head = java.util.Arrays.copyOf(Files.readAllBytes(png), 4);
            assertThat(head).containsExactly(0x89, 'P', 'N', 'G');
        }
    }

    @Test
    void badArgumentsFailWithExitCodeTwo(@TempDir Path dir) throws Exception {
        String f = file("avoidCollision.fcl");
        assertThat(run("eval", f, "distance=1").err()).contains("missing input(s): angle");
        assertThat(run("eval", f, "distance=1").code()).isEqualTo(2);
        assertThat(run("eval", f, "distance=1", "angle=x").err()).contains("input angle: not a number: 'x'");
        assertThat(run("eval", f, "speed=1", "angle=1").err()).contains("has no input 'speed'");
        assertThat(run("eval", f, "distance").err()).contains("expected name=value, found 'distance'");
        assertThat(run("eval", f, "--mode", "fast", "distance=1", "angle=1").code()).isEqualTo(2);
        assertThat(run("eval", f, "--block", "Nope", "distance=1", "angle=1").err())
                .contains("no function block 'Nope'");
        assertThat(run("eval", dir.resolve("none.fcl").toString(), "distance=1").err()).contains("no such file");
        assertThat(run("chart", f).code()).isEqualTo(2); // --out is required
        assertThat(run("frobnicate").code()).isEqualTo(2);
        assertThat(run().code()).isEqualTo(2);
        Path csv = dir.resolve("in.csv");
        Files.writeString(csv, "distance,angl\n1,2\n");
        Run noColumn = run("eval", f, "--csv", csv.toString());
        assertThat(noColumn.code()).isEqualTo(2);
        assertThat(noColumn.err()).contains("header has no column for input(s) angle");
        assertThat(noColumn.out()).isEmpty();
        Files.writeString(csv, "distance,angle\n1,2\n3,four\n");
        Run badCell = run("eval", f, "--csv", csv.toString());
        assertThat(badCell.code()).isEqualTo(2);
        assertThat(badCell.err()).contains(csv + ":3: column angle: not a number: 'four'");
        assertThat(badCell.out()).as("nothing printed before the check").isEmpty();
        for (String sub : List.of("check", "eval", "explain", "chart")) {
            Run help = run(sub, "--help");
            assertThat(help.code()).isZero();
            assertThat(help.out()).contains("Usage: smas fcl " + sub);
        }
    }
}
