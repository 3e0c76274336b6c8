package org.smas.auth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.auth.SessionFollower.Verdict;
import org.smas.protocol.ActionOp;
import org.smas.protocol.GameState;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.RobotAction;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;

/** Frames, subscriptions and actions bound to the simulator's session under a team secret. */
class SessionAuthTest {
    private static final TeamSecret SECRET = TeamSecret.of("team-7-secret");
    private static final Session FIRST = new Session(1_765_540_000_000L, "00112233445566778899aabbccddeeff");
    private static final Session RESTARTED = new Session(1_765_540_060_000L, "ffeeddccbbaa99887766554433221100");
    private final ProtocolCodec codec = new ProtocolCodec();

    private static VisionFrame frame(long tag) {
        return new VisionFrame(tag, 1, 0, List.of(new SeenObject(5, 3, 0.3, -0.1, 0.0),
                new SeenObject(6, 1, -1.25, 0.0, 0.0)), tag, 1_765_540_000_123_456L, GameState.RUNNING, false);
    }

    @Test
    void theSignedBytesAreThePlainFrameFollowedByItsFaPiece() throws ProtocolException {
        SessionSigner sim = new SessionSigner(SECRET, FIRST);
        byte[] plain = codec.encodeBytes(frame(1200));
        String wire = new String(sim.sign(plain), java.nio.charset.StandardCharsets.US_ASCII);
        assertThat(wire).startsWith(codec.encode(frame(1200)))
                .matches(".*;FA 1765540000000 00112233445566778899aabbccddeeff [0-9a-f]{24};");
        VisionFrame decoded = (VisionFrame) codec.decode(wire);
        assertThat(decoded).isEqualTo(sim.sign(frame(1200)));
        assertThat(codec.encode(decoded)).isEqualTo(wire);
        assertThat(decoded.withAuth(null)).isEqualTo(frame(1200));
    }

    @Test
    void withoutASecretTheFrameIsByteForByteAsBefore() {
        assertThat(codec.encode(frame(1200))).isEqualTo(
                "CH 1;TAG 1200;SCR 1 0;GM 1;TK 1200 1765540000123456 0;ID 5 3 0.3 -0.1 0.0;ID 6 1 -1.25 0.0 0.0;");
    }

    @Test
    void aMalformedFaPieceIsRefused() {
        assertThatThrownBy(() -> codec.decode("CH 1;TAG 1;SCR 0 0;FA 0 00112233445566778899aabbccddeeff abcdef01;"))
                .isInstanceOf(ProtocolException.class);
        assertThatThrownBy(() -> codec.decode("CH 1;TAG 1;SCR 0 0;FA 5 0011 abcdef01;"))
                .isInstanceOf(ProtocolException.class);
        assertThatThrownBy(() -> codec.decode("CH 1;TAG 1;SCR 0 0;FA 5 00112233445566778899aabbccddeeff abcdef01;"
                + "FA 5 00112233445566778899aabbccddeeff abcdef01;")).isInstanceOf(ProtocolException.class);
    }

    @Test
    void theFollowerTakesEachSessionsFramesInOrderAndSwitchesToALaterSessionForGood() {
        SessionFollower rcs = new SessionFollower(SECRET);
        SessionSigner first = new SessionSigner(SECRET, FIRST);
        SessionSigner second = new SessionSigner(SECRET, RESTARTED);
        assertThat(rcs.verify(frame(1))).isEqualTo(Verdict.UNSIGNED);
        assertThat(rcs.verify(first.sign(frame(1)))).isEqualTo(Verdict.NEW_SESSION);
        assertThat(rcs.verify(first.sign(frame(2)))).isEqualTo(Verdict.ACCEPTED);
        assertThat(rcs.verify(first.sign(frame(2)))).isEqualTo(Verdict.REPLAYED);
        assertThat(rcs.verify(new SessionSigner(TeamSecret.of("other-secret"), RESTARTED).sign(frame(9))))
                .isEqualTo(Verdict.BAD_MAC);
        VisionFrame signed = first.sign(frame(3));
        assertThat(rcs.verify(new VisionFrame(3, 9, 0, signed.objects(), 3, signed.sentMicros(), GameState.RUNNING,
                false, signed.auth()))).isEqualTo(Verdict.BAD_MAC);
        // the restarted simulator counts from 1 again
        assertThat(rcs.verify(second.sign(frame(1)))).isEqualTo(Verdict.NEW_SESSION);
        assertThat(rcs.session()).isEqualTo(RESTARTED);
        assertThat(rcs.verify(first.sign(frame(500)))).isEqualTo(Verdict.OLD_SESSION);
        assertThat(rcs.verify(second.sign(frame(2)))).isEqualTo(Verdict.ACCEPTED);
    }

    @Test
    void subscriptionsVerifyOnlyInTheirSessionWithAFreshCounter() {
        SessionFollower rcs = new SessionFollower(SECRET);
        VisionSubscription plain = new VisionSubscription(7, 4, 50123, 9, true);
        assertThat(rcs.sign(plain)).as("before any frame: unsigned").isEqualTo(plain);
        rcs.verify(new SessionSigner(SECRET, FIRST).sign(frame(1)));
        VisionSubscription signed = rcs.sign(plain);
        assertThat(signed.auth().epoch()).isEqualTo(FIRST.start());
        assertThat(new SessionSigner(SECRET, FIRST).verifies(signed, 0)).isTrue();
        assertThat(new SessionSigner(SECRET, FIRST).verifies(signed, signed.auth().counter())).as("replay").isFalse();
        assertThat(new SessionSigner(SECRET, RESTARTED).verifies(signed, 0)).as("another session").isFalse();
        assertThat(new SessionSigner(SECRET, FIRST).verifies(new VisionSubscription(7, 4, 50123, 8, true,
                signed.auth()), 0)).as("another robot").isFalse();
    }

    @Test
    void anActionSignedForOneSessionDoesNotVerifyInAnother() {
        RobotAction a = new RobotAction(4, 9, 0.5, 1.0, ActionOp.MOVE, 850, 0);
        ActionSigner rcs = new ActionSigner(SECRET, 9, 1_765_540_000_123L, FIRST);
        RobotAction before = rcs.sign(a);
        assertThat(new ActionVerifier(SECRET, FIRST).verify(before)).isEqualTo(ActionVerifier.Verdict.NEW_PERMIT);
        ActionVerifier restarted = new ActionVerifier(SECRET, RESTARTED);
        assertThat(restarted.verify(before)).as("a replay into the restarted simulator")
                .isEqualTo(ActionVerifier.Verdict.BAD_MAC);
        rcs.useSession(RESTARTED);
        assertThat(restarted.verify(rcs.sign(a))).isEqualTo(ActionVerifier.Verdict.NEW_PERMIT);
        assertThat(new ActionVerifier(SECRET).verify(rcs.sign(a))).as("a simulator without sessions")
                .isEqualTo(ActionVerifier.Verdict.BAD_MAC);
    }

    @Test
    void copiesAreBoundToTheSessionToo() {
        CopySigner coach = new CopySigner(SECRET, 1_765_540_000_500L);
        coach.useSession(FIRST);
        var copy = coach.sign(new org.smas.protocol.InstructionCopy(
                new org.smas.protocol.CoachInstruction(9, 1200, null, List.of())));
        assertThat(new CopyVerifier(SECRET, FIRST).verify(copy)).isEqualTo(ActionVerifier.Verdict.NEW_PERMIT);
        assertThat(new CopyVerifier(SECRET, RESTARTED).verify(copy)).isEqualTo(ActionVerifier.Verdict.BAD_MAC);
    }

    /** What a subscriber does with a datagram: decode it and check it with its bytes. */
    private Verdict received(SessionFollower rcs, String wire) throws ProtocolException {
        byte[] bytes = wire.getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        return rcs.verify((VisionFrame) codec.decode(wire), bytes, bytes.length);
    }

    private String signedWire(long tag) {
        return new String(new SessionSigner(SECRET, FIRST).sign(codec.encodeBytes(frame(tag))),
                java.nio.charset.StandardCharsets.US_ASCII);
    }

    @Test
    void theMacIsCheckedOverTheBytesAsTheyArrived() throws ProtocolException {
        SessionFollower rcs = new SessionFollower(SECRET);
        assertThat(received(rcs, signedWire(1))).isEqualTo(Verdict.NEW_SESSION);
        assertThat(received(rcs, signedWire(2) + "\n")).isEqualTo(Verdict.ACCEPTED);
        assertThat(received(rcs, signedWire(2))).isEqualTo(Verdict.REPLAYED);
        // an altered position, and an object added after the FA piece (outside the signed bytes)
        assertThat(received(rcs, signedWire(3).replace("ID 6 1 -1.25", "ID 6 1 -1.35"))).isEqualTo(Verdict.BAD_MAC);
        assertThat(received(rcs, signedWire(3) + "ID 7 1 0.5 0.5 0.0;")).isEqualTo(Verdict.BAD_MAC);
        assertThat(received(rcs, signedWire(3))).isEqualTo(Verdict.ACCEPTED);
    }

    @Test
    void aFrameWrittenOtherwiseStillVerifiesOverItsCanonicalText() throws ProtocolException {
        SessionFollower rcs = new SessionFollower(SECRET);
        // the signed canonical frame with extra white space and another spelling of a number
        String spaced = signedWire(1).replace("ID 5 3 0.3 -0.1 0.0;", "ID 5 3  0.30 -0.1 0.0 ;");
        assertThat(received(rcs, spaced)).isEqualTo(Verdict.NEW_SESSION);
        assertThat(SignedFrameText.signedLength("CH 1;TAG 1;SCR 0 0;".getBytes(), 19)).isEqualTo(-1);
        assertThat(SignedFrameText.signedLength("FA 1 2 3;".getBytes(), 9)).isEqualTo(-1);
        byte[] tail = "CH 1;TAG 1;SCR 0 0; FA 1 2 3 ; ".getBytes();
        assertThat(SignedFrameText.signedLength(tail, tail.length)).isEqualTo(20);
    }
}
