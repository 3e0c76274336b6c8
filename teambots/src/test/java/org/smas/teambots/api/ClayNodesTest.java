package org.smas.teambots.api;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import EDU.gatech.cc.is.clay.NodeBoolean;
import EDU.gatech.cc.is.clay.NodeVec2;
import EDU.gatech.cc.is.clay.NodeVec2Array;
import EDU.gatech.cc.is.clay.i_Merge_ba;
import EDU.gatech.cc.is.clay.v_Average_vv;
import EDU.gatech.cc.is.clay.v_Avoid_va;
import EDU.gatech.cc.is.clay.v_Closest_va;
import EDU.gatech.cc.is.clay.v_LinearAttraction_v;
import EDU.gatech.cc.is.clay.v_StaticWeightedSum_va;
import EDU.gatech.cc.is.clay.v_Swirl_vv;
import EDU.gatech.cc.is.clay.va_Subtract_vav;
import EDU.gatech.cc.is.util.Units;
import EDU.gatech.cc.is.util.Vec2;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Clay nodes as TeamBots 2.0e computes them: caching by timestamp, in-place changes, the node formulas. */
class ClayNodesTest {

    /** A source node that returns a fresh vector and logs the timestamps it was asked at. */
    private static final class Source extends NodeVec2 {
        final List<Long> calls = new ArrayList<>();
        double x;
        double y;

        Source(double x, double y) {
            this.x = x;
            this.y = y;
        }

        @Override
        public Vec2 Value(long ts) {
            calls.add(ts);
            return new Vec2(x, y);
        }
    }

    private static NodeVec2Array array(Vec2... vectors) {
        return new NodeVec2Array() {
            @Override
            public Vec2[] Value(long ts) {
                return vectors;
            }
        };
    }

    private static NodeBoolean constant(boolean b) {
        return new NodeBoolean() {
            @Override
            public boolean Value(long ts) {
                return b;
            }
        };
    }

    @Test
    void aCachedNodeAnswersItsInitialValueAtTimeZeroAndComputesOncePerStep() {
        Source a = new Source(2, 0);
        v_Average_vv avg = new v_Average_vv(a, new Source(0, 2));
        Vec2 first = avg.Value(0);
        assertThat(new double[] {first.x, first.y}).containsExactly(1, 0);
        assertThat(a.calls).isEmpty();
        avg.Value(50);
        avg.Value(50);
        avg.Value(40);
        assertThat(a.calls).containsExactly(50L);
        Vec2 v = avg.Value(-1);
        assertThat(a.calls).containsExactly(50L, -1L);
        assertThat(v.x).isCloseTo(1, within(1e-15));
        assertThat(v.y).isCloseTo(1, within(1e-15));
        assertThat(avg.Value(50)).isNotSameAs(avg.Value(50));
    }

    @Test
    void subtractRecomputesOnEveryCallAtTimeZeroAndReturnsFreshCopies() {
        Vec2 shared = new Vec2(1, 1);
        Source minus = new Source(1, 0);
        va_Subtract_vav sub = new va_Subtract_vav(array(shared), minus);
        Vec2[] out = sub.Value(0);
        sub.Value(0);
        assertThat(minus.calls).containsExactly(0L, 0L);
        assertThat(shared.x).isCloseTo(-1, within(1e-15)); // changed in place, twice
        assertThat(out[0]).isNotSameAs(shared);
    }

    @Test
    void linearAttractionWithZeroZonesIsAUnitVectorAtTheTarget() {
        Vec2 v = new v_LinearAttraction_v(0, 0, new Source(0, 3)).Value(50);
        assertThat(v.r).isCloseTo(1, within(1e-15));
        assertThat(v.t).isCloseTo(Math.PI / 2, within(1e-15));
        Vec2 ramp = new v_LinearAttraction_v(0.3, 0.2, new Source(0.25, 0)).Value(50);
        assertThat(ramp.r).isCloseTo(0.5, within(1e-12));
    }

    @Test
    void avoidanceInsideTheSafetyRadiusIsHugeAndRewritesTheInput() {
        Vec2 obstacle = new Vec2(0.1, 0);
        Vec2 v = new v_Avoid_va(1.0, 0.16, array(obstacle)).Value(50);
        assertThat(v.r).isCloseTo(Units.HUGE, within(1.0));
        assertThat(v.x).isNegative();
        assertThat(obstacle.t).isEqualTo(Math.PI);
        Vec2 far = new v_Avoid_va(0.5, 0.1, array(new Vec2(0, 0.3))).Value(50);
        assertThat(far.r).isCloseTo(0.5, within(1e-12));
        assertThat(far.y).isNegative();
    }

    @Test
    void swirlPushesSidewaysTowardsTheReference() {
        // obstacle dead ahead (east), reference slightly to the left: push to the left (north)
        Vec2 v = new v_Swirl_vv(0.5, 0, new Source(0.25, 0), new Source(1, 0.1)).Value(50);
        assertThat(v.x).isCloseTo(0, within(1e-12));
        assertThat(v.y).isCloseTo(0.5, within(1e-12));
        // obstacle behind the reference direction: no push
        assertThat(new v_Swirl_vv(0.5, 0, new Source(-0.25, 0), new Source(1, 0)).Value(50).r).isZero();
    }

    @Test
    void weightedSumStopsAtTheFirstEmptySlot() {
        v_StaticWeightedSum_va sum = new v_StaticWeightedSum_va();
        sum.embedded[0] = new Source(1, 0);
        sum.weights[0] = 2;
        sum.embedded[2] = new Source(0, 1);
        sum.weights[2] = 1;
        Vec2 v = sum.Value(50);
        assertThat(v.x).isCloseTo(2, within(1e-15));
        assertThat(v.y).isCloseTo(0, within(1e-15));
    }

    @Test
    void mergeReadsSlotZeroAsTheMostSignificantBit() {
        i_Merge_ba merge = new i_Merge_ba();
        merge.embedded[0] = constant(true);
        merge.embedded[1] = constant(false);
        merge.embedded[2] = constant(true);
        assertThat(merge.Value(-1)).isZero(); // the first −1 after creation answers the initial 0
        assertThat(merge.Value(0)).isEqualTo(5);
        assertThat(merge.intValue(0)).isEqualTo(5);
        assertThat(merge.booleanValue(0)).isTrue();
    }

    @Test
    void closestPicksTheFirstShortest() {
        Vec2 a = new Vec2(0, 0.2);
        Vec2 b = new Vec2(0.2, 0);
        Vec2 v = new v_Closest_va(array(new Vec2(1, 0), a, b)).Value(50);
        assertThat(v.y).isEqualTo(0.2);
        assertThat(new v_Closest_va(array()).Value(50).r).isZero();
    }
}
