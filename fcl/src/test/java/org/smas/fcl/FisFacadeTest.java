package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.smas.fcl.compat.FIS;
import org.smas.fcl.compat.FisBlock;

/** The jFuzzyLogic-shaped facade. */
class FisFacadeTest {

    @Test
    void readsLikeJFuzzyLogic() {
        FIS fis = FIS.load(ReferenceData.fis().resolve("ballPassing.fcl").toString(), true);
        FisBlock fb = fis.getFunctionBlock("AngleControl");
        fb.setVariable("distance", 4.0);
        fb.setVariable("angle", 30.0);
        fb.evaluate();
        assertThat(fb.getVariable("turn").getValue()).isCloseTo(150.0 / 7, within(1e-12));
        assertThat(fb.getVariable("turn").isOutput()).isTrue();
        assertThat(fb.getVariable("distance").getValue()).isEqualTo(4.0);
        assertThat(fis.getVariable("turn").getLatestDefuzzifiedValue()).isCloseTo(150.0 / 7, within(1e-12));

        FIS jfl = FIS.load("fcl/ballPassing.fcl", CogMode.JFL); // not a file here: the classpath resource
        jfl.setVariable("distance", 4.0);
        jfl.setVariable("angle", 30.0);
        jfl.evaluate();
        assertThat(jfl.getVariable("turn").getValue()).isEqualTo(21.428193664013467);
    }

    @Test
    void badNamesFailClearly() {
        FIS fis = FIS.load("fcl/avoidCollision.fcl");
        assertThatThrownBy(() -> fis.setVariable("dist", 1)).hasMessageContaining("no input 'dist'");
        assertThatThrownBy(() -> fis.getVariable("x")).hasMessageContaining("no input 'x'");
        assertThatThrownBy(() -> fis.getVariable("turn").setValue(3)).hasMessageContaining("turn is an output");
        // jFuzzyLogic's contract for its own calls: null, the reason on standard error; our own calls throw
        assertThat(FIS.createFromString("FUNCTION_BLOCK", false)).isNull();
        assertThat(FIS.load("no/such/file.fcl")).isNull();
        assertThatThrownBy(() -> FIS.load("no/such/file.fcl", org.smas.fcl.CogMode.EXACT))
                .isInstanceOf(FclException.class);
        assertThatThrownBy(() -> org.smas.fcl.FuzzySystem.parse("FUNCTION_BLOCK", "<string>"))
                .isInstanceOf(FclException.class).hasMessageStartingWith("<string>:1:15: expected");
    }
}
