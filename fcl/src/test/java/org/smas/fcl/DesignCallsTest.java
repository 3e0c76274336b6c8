package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
// the design imported net.sourceforge.jFuzzyLogic.FIS and net.sourceforge.jFuzzyLogic.rule.FuzzyRuleSet;
// jFuzzyLogic 3 code imports net.sourceforge.jFuzzyLogic.FunctionBlock and net.sourceforge.jFuzzyLogic.rule.Rule
import org.smas.fcl.compat.FIS;
import org.smas.fcl.compat.FunctionBlock;
import org.smas.fcl.compat.FuzzyRuleSet;
import org.smas.fcl.compat.Rule;

/** The design's fuzzy calls (jFuzzyLogic 1.x) and jFuzzyLogic 3's, written as their users write them; only the imports differ. */
class DesignCallsTest {

    /** The design's RCS pass-angle controller, in its own style (Java 6, jFuzzyLogic 1.2.1 calls). */
    static class AngleController {
        private FuzzyRuleSet fuzzyRuleSet;

        boolean init(String fileName) {
            FIS fis = FIS.load(fileName, true);
            if (fis == null) {
                System.err.println("Can't load file: '" + fileName + "'");
                return false;
            }
            fuzzyRuleSet = fis.getFuzzyRuleSet();
            return true;
        }

        double turn(double distance, double angle) {
            fuzzyRuleSet.setVariable("distance", distance);
            fuzzyRuleSet.setVariable("angle", angle);
            fuzzyRuleSet.evaluate();
            return fuzzyRuleSet.getVariable("turn").getLatestDefuzzifiedValue();
        }

        void showCharts() {
            fuzzyRuleSet.chart();
        }
    }

    @Test
    void theDesignsNullCheckCatchesAFileThatIsNotThere() {
        assertThat(new AngleController().init("no/such/ballPassing.fcl")).isFalse();
    }

    @Test
    void theDesignsCallsCompileAndGiveItsCheckValues(@TempDir Path charts) throws Exception {
        AngleController c = new AngleController();
        assertThat(c.init(ReferenceData.fis().resolve("ballPassing.fcl").toString())).isTrue();
        // DESIGN.md §6 worked check: (4.0, 30°) → 150/7 exactly; (7.0, 50°) → 210/17
        assertThat(c.turn(4.0, 30.0)).isCloseTo(150.0 / 7, within(1e-12));
        assertThat(c.turn(7.0, 50.0)).isCloseTo(210.0 / 17, within(1e-12));

        System.setProperty("smas.fcl.chartDir", charts.toString());
        try {
            c.showCharts();
        } finally {
            System.clearProperty("smas.fcl.chartDir");
        }
        try (var files = Files.list(charts)) {
            assertThat(files.map(p -> p.getFileName().toString()).sorted().toList()).containsExactly(
                    "AngleControl_angle.png", "AngleControl_distance.png", "AngleControl_turn.png");
        }
    }

    @Test
    void jFuzzyLogic3CallsReadMembershipsAndDegreesOfSupport() throws Exception {
        FIS fis = FIS.load(ReferenceData.fis().resolve("ballPassing.fcl").toString(), CogMode.JFL);
        FunctionBlock fb = fis.getFunctionBlock(null);
        fb.setVariable("distance", 4.0);
        fb.setVariable("angle", 30.0);
        fb.evaluate();
        // jFuzzyLogic's published value for the design's check (testdata/README.md)
        assertThat(fb.getVariable("turn").getValue()).isEqualTo(21.428193664013467);
        // close (2,0)(3,1)(5,1)(7,0) at 4 → 1; mediumDis (3,0)(6,1)(8,1)(12,0) at 4 → 1/3
        assertThat(fb.getVariable("distance").getMembership("close")).isEqualTo(1.0);
        assertThat(fb.getVariable("distance").getMembership("mediumDis")).isCloseTo(1.0 / 3, within(1e-15));

        // every rule's degree of support equals jFuzzyLogic's dump at (4.0, 30)
        ReferenceData.Csv dos = ReferenceData.csv("ballPassing_jfl_dos.csv");
        double[] row = dos.rows().stream().filter(r -> r[0] == 4.0 && r[1] == 30.0).findFirst().orElseThrow();
        List<Rule> rules = fis.getFunctionBlock("AngleControl").getFuzzyRuleBlock("No1").getRules();
        assertThat(rules).hasSize(25);
        for (Rule r : rules) {
            assertThat(r.getDegreeOfSupport()).as("rule " + r.getName()).isEqualTo(row[dos.column("No1_" + r.getName())]);
        }
        // the 1.x rule set is the same state
        assertThat(fis.getFuzzyRuleSet().getVariable("turn").getLatestDefuzzifiedValue()).isEqualTo(21.428193664013467);
    }
}
