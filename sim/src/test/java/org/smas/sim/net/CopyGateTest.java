package org.smas.sim.net;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.smas.auth.CopySigner;
import org.smas.auth.TeamSecret;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.TeamStrategy;

/** Only the coach's copies reach the record: signed ones under a secret, the first source's without. */
class CopyGateTest {
    private static final TeamSecret SECRET = TeamSecret.of("team-7-secret");
    private static final InetSocketAddress COACH = new InetSocketAddress("127.0.0.1", 50001);
    private static final InetSocketAddress STRANGER = new InetSocketAddress("127.0.0.1", 50666);

    private final AtomicLong clock = new AtomicLong();
    private final FrameTimes frames = new FrameTimes();
    private final InstructionIntake intake = new InstructionIntake(frames);

    CopyGateTest() {
        frames.sent(10, 0, true);
        for (long t = 0; t <= 10; t++) {
            intake.frameSent(t, t, true);
        }
    }

    private static InstructionCopy pass(long frame) {
        return new InstructionCopy(new CoachInstruction(frame, frame, new TeamStrategy(5, 7),
                List.of(new PlayerInstruction(9, 3, 7), new PlayerInstruction(7, 5, 9))));
    }

    private List<Long> drained() {
        List<Long> out = new ArrayList<>();
        intake.drain((c, tick) -> out.add(tick));
        return out;
    }

    @Test
    void underASecretForgedReplayedAndUnsignedCopiesAreRefused() {
        CopyGate gate = new CopyGate(SECRET, 2000, clock::get);
        intake.guardWith(gate);
        CopySigner coach = new CopySigner(SECRET, 1000);
        InstructionCopy genuine = coach.sign(pass(3));
        intake.onMessage(genuine, COACH);
        intake.onMessage(genuine, STRANGER); // a captured copy sent again
        intake.onMessage(pass(4), STRANGER); // unsigned
        intake.onMessage(pass(5).withAuth(new ActionAuth(1000, 99, "0123456789abcdef01234567")), STRANGER); // forged
        intake.onMessage(new CopySigner(TeamSecret.of("another-secret"), 5000).sign(pass(6)), STRANGER);
        assertThat(drained()).containsExactly(3L);
        assertThat(gate.refusedCounts()).containsEntry("replayed", 1L).containsEntry("unsigned", 1L)
                .containsEntry("bad_mac", 2L);
        // the signed coach may send from anywhere (the key decides)
        intake.onMessage(coach.sign(pass(7)), STRANGER);
        assertThat(drained()).containsExactly(7L);
        assertThat(intake.accepted()).isEqualTo(2);
    }

    @Test
    void withoutASecretTheFirstSourceIsTheCoachUntilItFallsSilent() {
        CopyGate gate = new CopyGate(null, 2000, clock::get);
        intake.guardWith(gate);
        intake.onMessage(pass(1), COACH);
        intake.onMessage(pass(2), STRANGER);
        clock.set(1_500_000_000L);
        intake.onMessage(pass(3), COACH);
        clock.set(3_000_000_000L);
        intake.onMessage(pass(4), STRANGER); // the coach was silent for 1.5 s only
        assertThat(drained()).containsExactly(1L, 3L);
        assertThat(gate.refusedCounts()).containsEntry("other_source", 2L);
        clock.set(6_000_000_000L);
        intake.onMessage(pass(5), STRANGER); // 4.5 s of silence: a restarted coach takes over
        assertThat(drained()).containsExactly(5L);
    }

    @Test
    void aCopyOfAFrameNeverSentIsRefusedAndLockstepWaitsOnlyForAKnownCoach() {
        assertThat(intake.answered(10)).as("no coach heard yet: nothing to wait for").isTrue();
        intake.onMessage(pass(11), COACH);
        assertThat(intake.unknownFrame()).isEqualTo(1);
        intake.onMessage(pass(9), COACH);
        assertThat(intake.answered(9)).isTrue();
        assertThat(intake.answered(10)).isFalse();
    }
}
