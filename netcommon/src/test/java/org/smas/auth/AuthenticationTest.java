package org.smas.auth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.auth.ActionVerifier.Verdict;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.ActionOp;
import org.smas.protocol.CodedAction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.Endpoint;
import org.smas.protocol.GrantAuth;
import org.smas.protocol.Message;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.RobotAction;
import org.smas.protocol.Side;

class AuthenticationTest {
    private static final TeamSecret SECRET = TeamSecret.of("team-7-secret");
    private static final TeamSecret OTHER = TeamSecret.of("team-8-secret");
    private final ProtocolCodec codec = new ProtocolCodec();

    private static RobotAction action(long tag, int robot) {
        return new RobotAction(tag, robot, 0.5477148459690647, 1.0, ActionOp.MOVE, 850, 0);
    }

    private Message wire(Message m) throws ProtocolException {
        return codec.decode(codec.encode(m));
    }

    @Test
    void withoutAuthenticationTheWireIsAsBefore() {
        assertThat(codec.encode(action(4, 9))).isEqualTo("CH 7;TAG 4;ID 9 0.5477148459690647 1.0 10;DT 850;");
        assertThat(codec.encode(new CodedAction(5, 6, 2))).isEqualTo("CH 7;TAG 5;ID 6 2;");
        assertThat(codec.encode(new PermitRequest(1, 0, "lab-pc-3", null))).isEqualTo("CH 7;TAG 1;PQ 0;NM lab-pc-3;");
        assertThat(codec.encode(new PermitDecline(6, 1, "all held"))).isEqualTo("CH 2;TAG 6;PD 1 all held;");
        assertThat(codec.encode(new PermitGrant(3, 8, Side.WEST, CoordinationMode.SYNCHRONIZED,
                new Endpoint("10.0.0.1", 40001), new Endpoint("10.0.0.1", 40002))))
                .isEqualTo("CH 2;TAG 3;PG 8 1 1;VS 10.0.0.1 40001;SIM 10.0.0.1 40002;");
    }

    @Test
    void newPiecesRoundTrip() throws Exception {
        ActionSigner signer = new ActionSigner(SECRET, 9, 1765540000123L);
        RobotAction signed = signer.sign(action(4, 9));
        assertThat(codec.encode(signed)).matches(
                "CH 7;TAG 4;ID 9 0\\.5477148459690647 1\\.0 10;DT 850;AU 1765540000123 1 [0-9a-f]{24};");
        assertThat(wire(signed)).isEqualTo(signed);
        CodedAction coded = signer.sign(new CodedAction(5, 9, ActionOp.CODE_KEEP));
        assertThat(coded.auth().counter()).isEqualTo(2);
        assertThat(wire(coded)).isEqualTo(coded);
        String n = Hmac.nonce();
        PermitRequest req = new PermitRequest(1, 0, "lab-pc-3", null, n, PermitAuth.answer(SECRET, n, n, 0, "x"));
        assertThat(wire(req)).isEqualTo(req);
        PermitDecline challenge = new PermitDecline(2, DeclineReason.CHALLENGE, "answer the challenge", n);
        assertThat(codec.encode(challenge)).isEqualTo("CH 2;TAG 2;PD 5 answer the challenge;AC " + n + ";");
        assertThat(wire(challenge)).isEqualTo(challenge);
        PermitGrant grant = new PermitGrant(3, 8, Side.WEST, CoordinationMode.SYNCHRONIZED,
                new Endpoint("h", 1), new Endpoint("h", 2), new GrantAuth(7, PermitAuth.grantProof(SECRET, n, n, 8, 7)));
        assertThat(wire(grant)).isEqualTo(grant);
    }

    @Test
    void badAuthenticationPiecesAreMalformed() {
        for (String bad : new String[] {"CH 7;TAG 4;ID 9 2;AU 0 1 0123456789abcdef;",
                "CH 7;TAG 4;ID 9 2;AU 1 1 XYZ;", "CH 7;TAG 4;ID 9 2;AU 1 1 0123456789abcdef;AU 1 2 0123456789abcdef;",
                "CH 7;TAG 4;ID 9 2;AU 1 1;", "CH 7;TAG 1;PQ 0;AN 12;", "CH 2;TAG 1;PD 5;AC 0123;"}) {
            assertThatThrownBy(() -> codec.decode(bad)).as(bad).isInstanceOf(ProtocolException.class);
        }
    }

    @Test
    void onlyFreshActionsSignedWithTheRobotsCurrentPermitKeyAreTaken() {
        ActionVerifier sim = new ActionVerifier(SECRET);
        ActionSigner robot9 = new ActionSigner(SECRET, 9, 100);
        RobotAction first = robot9.sign(action(1, 9));
        RobotAction second = robot9.sign(action(2, 9));
        assertThat(sim.verify(action(1, 9))).isEqualTo(Verdict.UNSIGNED);
        assertThat(sim.verify(first)).isEqualTo(Verdict.NEW_PERMIT);
        assertThat(sim.verify(second)).isEqualTo(Verdict.ACCEPTED);
        // replays, of the last and of an earlier one
        assertThat(sim.verify(second)).isEqualTo(Verdict.REPLAYED);
        assertThat(sim.verify(first)).isEqualTo(Verdict.REPLAYED);
        // altered: another steer, another robot id, a higher counter with the old MAC
        assertThat(sim.verify(new RobotAction(3, 9, 0.1, 1.0, ActionOp.MOVE_AND_KICK, 850, 0, second.auth())))
                .isEqualTo(Verdict.BAD_MAC);
        ActionAuth bumped = new ActionAuth(100, 99, second.auth().mac());
        assertThat(sim.verify(second.withAuth(bumped))).isEqualTo(Verdict.BAD_MAC);
        // a teammate's key (robot 7's permit) cannot move robot 9; nor can a key from another secret
        ActionSigner robot7 = new ActionSigner(SECRET, 7, 100);
        RobotAction by7 = robot7.sign(action(3, 7));
        RobotAction as9 = new RobotAction(3, 9, by7.steer(), by7.speed(), by7.op(), by7.decisionMicros(), 0, by7.auth());
        assertThat(sim.verify(as9)).isEqualTo(Verdict.BAD_MAC);
        assertThat(sim.verify(new ActionSigner(OTHER, 9, 100).sign(action(3, 9)))).isEqualTo(Verdict.BAD_MAC);
        assertThat(sim.verify(new ActionSigner(OTHER, 9, 200).sign(action(3, 9)))).isEqualTo(Verdict.BAD_MAC);
        // forged MAC
        assertThat(sim.verify(action(3, 9).withAuth(new ActionAuth(100, 50, "0123456789abcdef01234567"))))
                .isEqualTo(Verdict.BAD_MAC);
        assertThat(sim.epochOf(9)).isEqualTo(100);
        // a restarted holder with a new permit takes over at once; the old permit is dead from then on
        ActionSigner restarted = new ActionSigner(SECRET, 9, 101);
        assertThat(sim.verify(restarted.sign(action(4, 9)))).isEqualTo(Verdict.NEW_PERMIT);
        assertThat(sim.verify(robot9.sign(action(5, 9)))).isEqualTo(Verdict.OLD_PERMIT);
        assertThat(sim.verify(restarted.sign(action(5, 9)))).isEqualTo(Verdict.ACCEPTED);
        assertThat(sim.verify(robot7.sign(action(5, 7)))).isEqualTo(Verdict.NEW_PERMIT);
    }

    @Test
    void aSignerSignsOnlyItsRobot() {
        ActionSigner s = new ActionSigner(SECRET, 9, 1);
        assertThatThrownBy(() -> s.sign(action(1, 8))).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void permitAnswersAndProofsDependOnEverything() {
        String c = Hmac.nonce();
        String r = Hmac.nonce();
        assertThat(c).hasSize(32).isNotEqualTo(r);
        String answer = PermitAuth.answer(SECRET, c, r, 0, "rcs-1");
        assertThat(answer).hasSize(32);
        assertThat(PermitAuth.answerIsRight(SECRET, c, r, 0, "rcs-1", answer)).isTrue();
        assertThat(PermitAuth.answerIsRight(SECRET, Hmac.nonce(), r, 0, "rcs-1", answer)).isFalse();
        assertThat(PermitAuth.answerIsRight(SECRET, c, r, 7, "rcs-1", answer)).isFalse();
        assertThat(PermitAuth.answerIsRight(SECRET, c, r, 0, "rcs-2", answer)).isFalse();
        assertThat(PermitAuth.answerIsRight(OTHER, c, r, 0, "rcs-1", answer)).isFalse();
        assertThat(PermitAuth.answerIsRight(SECRET, c, r, 0, "rcs-1", null)).isFalse();
        String proof = PermitAuth.grantProof(SECRET, c, r, 8, 5);
        assertThat(PermitAuth.grantIsGenuine(SECRET, c, r, 8, 5, proof)).isTrue();
        assertThat(PermitAuth.grantIsGenuine(SECRET, c, r, 9, 5, proof)).isFalse();
        assertThat(PermitAuth.grantIsGenuine(SECRET, c, r, 8, 6, proof)).isFalse();
        assertThat(PermitAuth.actionKey(SECRET, 8, 5, null)).isNotEqualTo(PermitAuth.actionKey(SECRET, 8, 6, null))
                .isNotEqualTo(PermitAuth.actionKey(SECRET, 9, 5, null));
    }

    @Test
    void secretsComeFromTheOptionOrAKeyFile(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("team.key");
        Files.writeString(file, "  team-7-secret \nignored\n");
        assertThat(TeamSecret.fromOptions(null, file)).isEqualTo(SECRET);
        assertThat(TeamSecret.fromOptions("team-7-secret", null)).isEqualTo(SECRET);
        assertThat(TeamSecret.fromOptions(null, null)).isNull();
        assertThat(SECRET.toString()).doesNotContain("team-7");
        assertThatThrownBy(() -> TeamSecret.fromOptions("team-7-secret", file)).hasMessageContaining("not both");
        assertThatThrownBy(() -> TeamSecret.of("short")).hasMessageContaining("at least 8");
        assertThatThrownBy(() -> TeamSecret.fromFile(dir.resolve("missing"))).hasMessageContaining("cannot read");
    }

    private static org.smas.protocol.InstructionCopy copy(long tag) {
        return new org.smas.protocol.InstructionCopy(new org.smas.protocol.CoachInstruction(tag, tag + 100,
                new org.smas.protocol.TeamStrategy(5, 7), java.util.List.of(new org.smas.protocol.PlayerInstruction(9,
                3, 7), new org.smas.protocol.PlayerInstruction(7, 5, 9))));
    }

    @Test
    void instructionCopiesVerifyOnlyFromTheCoachWithTheSecret() throws Exception {
        CopySigner coach = new CopySigner(SECRET, 1000);
        CopyVerifier sim = new CopyVerifier(SECRET);
        var first = (org.smas.protocol.InstructionCopy) wire(coach.sign(copy(1)));
        assertThat(sim.verify(first)).isEqualTo(Verdict.NEW_PERMIT);
        assertThat(sim.verify((org.smas.protocol.InstructionCopy) wire(coach.sign(copy(2))))).isEqualTo(Verdict.ACCEPTED);
        // a replay, an unsigned copy, an altered one and one under another secret are refused
        assertThat(sim.verify(first)).isEqualTo(Verdict.REPLAYED);
        assertThat(sim.verify(copy(3))).isEqualTo(Verdict.UNSIGNED);
        var signed = coach.sign(copy(4));
        var altered = new org.smas.protocol.InstructionCopy(new org.smas.protocol.CoachInstruction(4, 104,
                new org.smas.protocol.TeamStrategy(5, 8), signed.instruction().players()), signed.auth());
        assertThat(sim.verify(altered)).isEqualTo(Verdict.BAD_MAC);
        assertThat(sim.verify(new CopySigner(OTHER, 2000).sign(copy(5)))).isEqualTo(Verdict.BAD_MAC);
        // a robot's action key cannot sign a copy: the coach key is its own
        assertThat(sim.verify(signed)).isEqualTo(Verdict.ACCEPTED);
        // a restarted coach takes over at once; the old one is refused from then on
        CopySigner restarted = new CopySigner(SECRET, 3000);
        assertThat(sim.verify(restarted.sign(copy(6)))).isEqualTo(Verdict.NEW_PERMIT);
        assertThat(sim.verify(coach.sign(copy(7)))).isEqualTo(Verdict.OLD_PERMIT);
        assertThat(sim.epoch()).isEqualTo(3000);
    }
}
