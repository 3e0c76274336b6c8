package org.smas.teambots.api;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import EDU.gatech.cc.is.util.Units;
import EDU.gatech.cc.is.util.Vec2;
import org.junit.jupiter.api.Test;

/** Vec2's and Units' arithmetic, exactly as TeamBots 2.0e's (exact replay of a team depends on it). */
class Vec2Test {

    @Test
    void theDefaultVectorIsTheUnitVectorEast() {
        Vec2 v = new Vec2();
        assertThat(new double[] {v.x, v.y, v.r, v.t}).containsExactly(1, 0, 1, 0);
    }

    @Test
    void lengthIsSqrtOfSquaresNotHypot() {
        // a pair where the two differ in the last bit
        double x = 0.9637047970232077;
        double y = 0.9398653887819098;
        Vec2 v = new Vec2(x, y);
        assertThat(v.r).isEqualTo(1.346132937282092).isNotEqualTo(Math.hypot(x, y));
        assertThat(v.t).isEqualTo(StrictMath.atan2(y, x));
    }

    @Test
    void constructorAnglesLieInMinusPiToPiAndZeroHasAngleZero() {
        assertThat(new Vec2(-1, -1e-300).t).isBetween(-Math.PI, 0.0);
        assertThat(new Vec2(-1, 0).t).isEqualTo(Math.PI);
        assertThat(new Vec2(0, 0).t).isZero();
    }

    @Test
    void settWrapsIntoZeroToTwoPiAndKeepsTheLength() {
        Vec2 v = new Vec2(0, 2);
        v.sett(-Math.PI / 2);
        assertThat(v.t).isEqualTo(3 * Math.PI / 2);
        assertThat(v.r).isEqualTo(2);
        assertThat(v.y).isCloseTo(-2, within(1e-15));
        v.rotate(Math.PI);
        assertThat(v.t).isCloseTo(Math.PI / 2, within(1e-15));
    }

    @Test
    void negativeLengthTurnsTheVectorRound() {
        Vec2 v = new Vec2(1, 0);
        v.setr(-0.5);
        assertThat(v.r).isEqualTo(0.5);
        assertThat(v.t).isEqualTo(Math.PI);
        assertThat(v.x).isEqualTo(-0.5);
    }

    @Test
    void aZeroVectorKeepsItsLastAngle() {
        Vec2 v = new Vec2(0, 1);
        v.sub(new Vec2(0, 1));
        assertThat(v.r).isZero();
        assertThat(v.t).isEqualTo(Math.PI / 2);
        v.setx(0);
        assertThat(v.t).isEqualTo(Math.PI / 2);
    }

    @Test
    void addAndSubWorkFromXAndYEvenAfterADirectFieldWrite() {
        Vec2 v = new Vec2(1, 1);
        v.y = 0; // as the Doog teams do, leaving r and t stale
        v.sub(new Vec2(0, 0));
        assertThat(v.r).isEqualTo(1);
        assertThat(v.t).isZero();
    }

    @Test
    void unitsHugeIsTheFloatLiteralWidened() {
        assertThat(Units.HUGE).isEqualTo(1.00000000376832E14);
    }

    @Test
    void bestTurnIsTheSignedShortestTurn() {
        assertThat(Units.BestTurnRad(0.1, 2 * Math.PI - 0.1)).isCloseTo(-0.2, within(1e-12));
        assertThat(Units.BestTurnRad(-0.1, 0.1)).isCloseTo(0.2, within(1e-12));
        assertThat(Units.ClipRad(2 * Math.PI)).isZero();
        assertThat(Units.ClipRad(-Math.PI / 2)).isEqualTo(3 * Math.PI / 2);
    }
}
