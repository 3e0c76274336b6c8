package org.smas.coach.permits;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.smas.coach.CoachConfig;
import org.smas.coach.FakeConnection;
import org.smas.coach.instructions.Broadcaster;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.Endpoint;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.Side;

class PermitDeskTest {

    private final AtomicLong now = new AtomicLong(10_000);
    private final AtomicLong tags = new AtomicLong();
    private final CoachConfig config = CoachConfig.builder().vision(new Endpoint("127.0.0.1", 41001))
            .sim(new Endpoint("127.0.0.1", 41002)).advertiseHost("192.168.1.20").build();
    private final PermitRegistry registry = new PermitRegistry(Side.WEST, null, 3_000, now::get);
    private final Broadcaster broadcaster = new Broadcaster(Side.WEST);
    private final List<Integer> welcomed = new ArrayList<>();
    private final PermitDesk desk = new PermitDesk(config, registry, broadcaster, tags::incrementAndGet, now::get,
            welcomed::add);

    @Test
    void fiveGrantsWithEverythingToPlayThenADecline() {
        Set<Integer> ids = new HashSet<>();
        for (int i = 0; i < 5; i++) {
            FakeConnection c = new FakeConnection("127.0.0.1", 50000 + i);
            desk.onConnect(c);
            desk.onMessage(c, new PermitRequest(1, 0, "rcs" + i, null));
            PermitGrant g = (PermitGrant) c.last();
            ids.add(g.robotId());
            assertThat(g.side()).isEqualTo(Side.WEST);
            assertThat(g.mode()).isEqualTo(CoordinationMode.SYNCHRONIZED);
            assertThat(g.vision()).isEqualTo(new Endpoint("192.168.1.20", 41001));
            assertThat(g.sim()).isEqualTo(new Endpoint("192.168.1.20", 41002));
        }
        assertThat(ids).containsExactlyInAnyOrder(6, 7, 8, 9, 10);
        assertThat(welcomed).containsExactly(6, 7, 8, 9, 10);
        FakeConnection sixth = new FakeConnection("127.0.0.1", 50010);
        desk.onMessage(sixth, new PermitRequest(1, 0, null, null));
        assertThat(sixth.last()).isInstanceOfSatisfying(PermitDecline.class,
                d -> assertThat(d.reason()).isEqualTo(DeclineReason.TEAM_FULL));
        assertThat(sixth.isOpen()).as("a declined robot may ask again").isTrue();
    }

    @Test
    void reconnectGetsTheSameIdAndTheNewChannel() {
        FakeConnection first = new FakeConnection("127.0.0.1", 50000);
        desk.onMessage(first, new PermitRequest(1, 0, null, null));
        int id = ((PermitGrant) first.last()).robotId();
        desk.onDisconnect(first);
        assertThat(broadcaster.attached(id)).isFalse();
        now.addAndGet(1_000);
        FakeConnection again = new FakeConnection("127.0.0.1", 50001);
        desk.onMessage(again, new PermitRequest(2, id, null, null));
        assertThat(again.last()).isInstanceOfSatisfying(PermitGrant.class,
                g -> assertThat(g.robotId()).isEqualTo(id));
        broadcaster.broadcast(new CoachInstruction(99, -1, null, List.of()));
        assertThat(again.last()).isInstanceOf(CoachInstruction.class);
        assertThat(first.sent()).hasSize(1);
    }

    @Test
    void tagsIncreaseAcrossMessages() {
        FakeConnection a = new FakeConnection("127.0.0.1", 50000);
        FakeConnection b = new FakeConnection("127.0.0.1", 50001);
        desk.onMessage(a, new PermitRequest(1, 0, null, null));
        desk.onMessage(b, new PermitRequest(1, 0, null, null));
        assertThat(b.last().tag()).isGreaterThan(a.last().tag());
    }

    @Test
    void fullOutboundQueueCountsDropsInsteadOfBlocking() {
        FakeConnection tight = new FakeConnection("127.0.0.1", 50000, 2);
        desk.onMessage(tight, new PermitRequest(1, 0, null, null)); // the grant takes one place
        for (int i = 0; i < 5; i++) {
            broadcaster.broadcast(new CoachInstruction(10 + i, -1, null, List.of()));
        }
        assertThat(broadcaster.sent(6)).isEqualTo(1);
        assertThat(broadcaster.dropped(6)).isEqualTo(4);
        assertThat(broadcaster.totalDropped()).isEqualTo(4);
    }
}
