package org.smas.coach.permits;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.Side;

class PermitRegistryTest {

    private final AtomicLong now = new AtomicLong(1_000);
    private final PermitRegistry registry = new PermitRegistry(Side.WEST, null, 3_000, now::get);

    private static PermitRequest any() {
        return new PermitRequest(1, 0, null, null);
    }

    private static PermitRequest wanting(int id) {
        return new PermitRequest(1, id, null, null);
    }

    @Test
    void fiveDistinctIdsThenTeamFull() {
        List<Integer> ids = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            PermitRegistry.Outcome o = registry.request(new Object(), "10.0.0." + i, "r" + i, any());
            ids.add(((PermitRegistry.Granted) o).robotId());
        }
        assertThat(ids).containsExactly(6, 7, 8, 9, 10);
        assertThat(registry.held()).isEqualTo(5);
        PermitRegistry.Outcome sixth = registry.request(new Object(), "10.0.0.9", "r9", any());
        assertThat(sixth).isInstanceOfSatisfying(PermitRegistry.Declined.class,
                d -> assertThat(d.reason()).isEqualTo(DeclineReason.TEAM_FULL));
        assertThat(registry.granted()).isEqualTo(5);
        assertThat(registry.declined()).isEqualTo(1);
    }

    @Test
    void droppedIdIsReservedForItsHostDuringTheGracePeriod() {
        Object a = new Object();
        registry.request(a, "10.0.0.1", "10.0.0.1:5000", any());
        assertThat(registry.release(a)).isEqualTo(6);
        assertThat(registry.isLive(6)).isFalse();
        // a newcomer asking for any id does not get the reserved one
        assertThat(registry.request(new Object(), "10.0.0.2", "x", any()))
                .isEqualTo(new PermitRegistry.Granted(7, false));
        // another host may not take it
        assertThat(registry.request(new Object(), "10.0.0.2", "y", wanting(6)))
                .isInstanceOfSatisfying(PermitRegistry.Declined.class,
                        d -> assertThat(d.reason()).isEqualTo(DeclineReason.ID_HELD));
        now.addAndGet(2_999);
        assertThat(registry.request(new Object(), "10.0.0.1", "10.0.0.1:5001", wanting(6)))
                .isEqualTo(new PermitRegistry.Granted(6, true));
        assertThat(registry.isLive(6)).isTrue();
    }

    @Test
    void reservationLapsesAfterTheGracePeriod() {
        Object a = new Object();
        registry.request(a, "10.0.0.1", "a", any());
        registry.release(a);
        now.addAndGet(3_000);
        assertThat(registry.snapshot()).isEmpty();
        assertThat(registry.request(new Object(), "10.0.0.2", "b", any()))
                .isEqualTo(new PermitRegistry.Granted(6, false));
    }

    @Test
    void reservedIdsCountAgainstTheTeamUntilTheyLapse() {
        List<Object> conns = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            conns.add(new Object());
            registry.request(conns.get(i), "h", "r" + i, any());
        }
        registry.release(conns.get(2));
        assertThat(registry.held()).isEqualTo(4);
        assertThat(registry.request(new Object(), "h", "z", any()))
                .isInstanceOfSatisfying(PermitRegistry.Declined.class,
                        d -> assertThat(d.reason()).isEqualTo(DeclineReason.TEAM_FULL));
        now.addAndGet(5_000);
        assertThat(registry.request(new Object(), "h", "z", any())).isEqualTo(new PermitRegistry.Granted(8, false));
    }

    @Test
    void idHeldByALiveConnectionIsDeclined() {
        registry.request(new Object(), "h", "a", wanting(9));
        assertThat(registry.request(new Object(), "h", "b", wanting(9)))
                .isInstanceOfSatisfying(PermitRegistry.Declined.class,
                        d -> assertThat(d.reason()).isEqualTo(DeclineReason.ID_HELD));
    }

    @Test
    void idOfTheOtherTeamIsMalformed() {
        assertThat(registry.request(new Object(), "h", "a", wanting(12)))
                .isInstanceOfSatisfying(PermitRegistry.Declined.class,
                        d -> assertThat(d.reason()).isEqualTo(DeclineReason.MALFORMED));
    }

    @Test
    void secondRequestOnTheSameConnectionGetsTheSamePermit() {
        Object a = new Object();
        registry.request(a, "h", "a", any());
        assertThat(registry.request(a, "h", "a", wanting(9))).isEqualTo(new PermitRegistry.Granted(6, false));
        assertThat(registry.held()).isEqualTo(1);
    }

    @Test
    void wrongSecretIsDeclined() {
        PermitRegistry guarded = new PermitRegistry(Side.WEST, "s3cret", 3_000, now::get);
        assertThat(guarded.request(new Object(), "h", "a", any()))
                .isInstanceOfSatisfying(PermitRegistry.Declined.class,
                        d -> assertThat(d.reason()).isEqualTo(DeclineReason.BAD_SECRET));
        assertThat(guarded.request(new Object(), "h", "a", new PermitRequest(2, 0, null, "nope")))
                .isInstanceOf(PermitRegistry.Declined.class);
        assertThat(guarded.request(new Object(), "h", "a", new PermitRequest(3, 0, "rcs", "s3cret")))
                .isEqualTo(new PermitRegistry.Granted(6, false));
    }

    @Test
    void eastTeamHandsOutElevenToFifteen() {
        PermitRegistry east = new PermitRegistry(Side.EAST, null, 0, now::get);
        List<Integer> ids = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            ids.add(((PermitRegistry.Granted) east.request(new Object(), "h", "r", any())).robotId());
        }
        assertThat(ids).containsExactly(11, 12, 13, 14, 15);
    }

    @Test
    void zeroGraceFreesAtOnce() {
        PermitRegistry quick = new PermitRegistry(Side.WEST, null, 0, now::get);
        Object a = new Object();
        quick.request(a, "h", "a", any());
        quick.release(a);
        assertThat(quick.snapshot()).isEmpty();
    }

    @Test
    void releasingAnUnknownConnectionChangesNothing() {
        registry.request(new Object(), "h", "a", any());
        assertThat(registry.release(new Object())).isEqualTo(-1);
        assertThat(registry.held()).isEqualTo(1);
    }
}
