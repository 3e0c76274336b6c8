package org.smas.auth;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;
import org.junit.jupiter.api.Test;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;

/**
 * The worked example of docs/SECURITY.md ("Byte-exact MAC inputs"): every value the document states is
 * recomputed from the document's own inputs twice — by the rule the document states (HMAC-SHA256 over
 * length-prefixed parts, written out by hand here) and by the project's code — and must be the document's.
 */
class DocumentedMacExamplesTest {
    private static final Path DOC = Path.of("..", "docs", "SECURITY.md");
    private static final Pattern BLOCK = Pattern.compile(
            "<!-- worked example: checked by DocumentedMacExamplesTest -->\\s*```text\\n(.*?)```", Pattern.DOTALL);
    private static final Pattern LINE = Pattern.compile("^(\\S+)\\s{2,}(.*)$");
    private final ProtocolCodec codec = new ProtocolCodec();

    static Map<String, String> example() throws IOException {
        Matcher m = BLOCK.matcher(Files.readString(DOC, StandardCharsets.UTF_8));
        assertThat(m.find()).as("the worked example block in " + DOC).isTrue();
        Map<String, String> values = new LinkedHashMap<>();
        for (String line : m.group(1).split("\n")) {
            Matcher l = LINE.matcher(line);
            if (l.matches()) {
                values.put(l.group(1), l.group(2));
            }
        }
        return values;
    }

    /** The document's rule: each part as its length in decimal, ':' and its ASCII bytes, one after another. */
    static String input(String... parts) {
        StringBuilder b = new StringBuilder();
        for (String p : parts) {
            b.append(p.length()).append(':').append(p);
        }
        return b.toString();
    }

    static byte[] hmac(byte[] key, String input) throws Exception {
        Mac mac = Mac.getInstance("HmacSHA256");
        mac.init(new SecretKeySpec(key, "HmacSHA256"));
        return mac.doFinal(input.getBytes(StandardCharsets.US_ASCII));
    }

    static String hex(byte[] b, int bytes) {
        StringBuilder s = new StringBuilder();
        for (int i = 0; i < bytes; i++) {
            s.append(String.format("%02x", b[i]));
        }
        return s.toString();
    }

    private static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }

    @Test
    void theDocumentsValuesFollowFromItsInputsByItsRule() throws Exception {
        Map<String, String> d = example();
        byte[] secret = ascii(d.get("secret"));
        String start = d.get("session.start");
        String nonce = d.get("session.nonce");

        // frames: frameKey = HMAC(secret, parts), mac = first 12 bytes of HMAC(frameKey, len:text)
        assertThat(d.get("frameKey.input")).isEqualTo(input("smas-frame-key-v1", start, nonce));
        byte[] frameKey = hmac(secret, d.get("frameKey.input"));
        assertThat(d.get("frameKey")).isEqualTo(hex(frameKey, 32));
        String frame = d.get("frame.text");
        assertThat(d.get("frame.input")).isEqualTo(input(frame));
        String frameMac = hex(hmac(frameKey, d.get("frame.input")), 12);
        assertThat(d.get("frame.signed")).isEqualTo(frame + "FA " + start + " " + nonce + " " + frameMac + ";");

        // subscriptions: AU start counter mac, mac over (text, start, counter) under the frame key
        assertSignedWithAu(d, "subscription", frameKey, start);

        // the permit exchange
        String coachNonce = d.get("permit.coachNonce");
        String rcsNonce = d.get("permit.rcsNonce");
        String wanted = d.get("permit.wantedId");
        String name = d.get("permit.name");
        assertThat(d.get("permit.answer")).isEqualTo(hex(hmac(secret,
                input("smas-permit-v1", coachNonce, rcsNonce, wanted, name)), 16));
        String robot = d.get("grant.robotId");
        String epoch = d.get("grant.epoch");
        assertThat(d.get("grant.proof")).isEqualTo(hex(hmac(secret,
                input("smas-grant-v1", coachNonce, rcsNonce, robot, epoch)), 16));

        // actions: the permit's key for this session, mac over (text, epoch, counter)
        assertThat(d.get("actionKey.input")).isEqualTo(input("smas-action-key-v2", robot, epoch, start, nonce));
        byte[] actionKey = hmac(secret, d.get("actionKey.input"));
        assertThat(d.get("actionKey")).isEqualTo(hex(actionKey, 32));
        assertSignedWithAu(d, "action", actionKey, epoch);

        // instruction copies: the coach's key for this session
        String coachEpoch = d.get("copy.coachEpoch");
        assertThat(d.get("coachKey.input")).isEqualTo(input("smas-coach-key-v2", coachEpoch, start, nonce));
        byte[] coachKey = hmac(secret, d.get("coachKey.input"));
        assertSignedWithAu(d, "copy", coachKey, coachEpoch);
    }

    /** {@code what.signed} = {@code what.text} + {@code AU epoch counter mac;}, the MAC over (text, epoch, counter). */
    private static void assertSignedWithAu(Map<String, String> d, String what, byte[] key, String epoch)
            throws Exception {
        String text = d.get(what + ".text");
        String counter = d.get(what + ".counter");
        assertThat(d.get(what + ".input")).isEqualTo(input(text, epoch, counter));
        assertThat(d.get(what + ".signed")).isEqualTo(text + "AU " + epoch + " " + counter + " "
                + hex(hmac(key, d.get(what + ".input")), 12) + ";");
    }

    @Test
    void theProjectsCodeGivesTheDocumentsValues() throws Exception {
        Map<String, String> d = example();
        TeamSecret secret = TeamSecret.of(d.get("secret"));
        Session session = new Session(Long.parseLong(d.get("session.start")), d.get("session.nonce"));
        SessionSigner sim = new SessionSigner(secret, session);
        VisionFrame frame = (VisionFrame) codec.decode(d.get("frame.text"));
        assertThat(codec.encode(frame)).as("the example frame is canonical").isEqualTo(d.get("frame.text"));
        assertThat(new String(sim.sign(codec.encodeBytes(frame)), StandardCharsets.US_ASCII))
                .isEqualTo(d.get("frame.signed"));
        VisionFrame signed = (VisionFrame) codec.decode(d.get("frame.signed"));
        assertThat(new SessionFollower(secret).verify(signed)).isEqualTo(SessionFollower.Verdict.NEW_SESSION);

        VisionSubscription sub = (VisionSubscription) codec.decode(d.get("subscription.signed"));
        assertThat(codec.encode(sub.withAuth(null))).isEqualTo(d.get("subscription.text"));
        assertThat(sim.verifies(sub, 0)).isTrue();

        String coachNonce = d.get("permit.coachNonce");
        String rcsNonce = d.get("permit.rcsNonce");
        int robot = Integer.parseInt(d.get("grant.robotId"));
        long epoch = Long.parseLong(d.get("grant.epoch"));
        assertThat(PermitAuth.answer(secret, coachNonce, rcsNonce, Integer.parseInt(d.get("permit.wantedId")),
                d.get("permit.name"))).isEqualTo(d.get("permit.answer"));
        assertThat(PermitAuth.grantProof(secret, coachNonce, rcsNonce, robot, epoch)).isEqualTo(d.get("grant.proof"));
        assertThat(hex(PermitAuth.actionKey(secret, robot, epoch, session), 32)).isEqualTo(d.get("actionKey"));

        RobotAction action = (RobotAction) codec.decode(d.get("action.signed"));
        assertThat(codec.encode(action.withAuth(null))).isEqualTo(d.get("action.text"));
        ActionAuth au = action.auth();
        assertThat(au.counter()).isEqualTo(Long.parseLong(d.get("action.counter")));
        assertThat(new ActionVerifier(secret, session).verify(action)).isEqualTo(ActionVerifier.Verdict.NEW_PERMIT);

        InstructionCopy copy = (InstructionCopy) codec.decode(d.get("copy.signed"));
        assertThat(codec.encode(copy.withAuth(null))).isEqualTo(d.get("copy.text"));
        assertThat(new CopyVerifier(secret, session).verify(copy)).isEqualTo(ActionVerifier.Verdict.NEW_PERMIT);
        assertThat(List.of(d.get("frame.text"), d.get("action.text"))).allMatch(t -> t.endsWith(";"));
    }

    @Test
    void theProtocolsExamplesAreTheWorkedExamples() throws Exception {
        Map<String, String> d = example();
        String protocol = Files.readString(Path.of("..", "docs", "PROTOCOL.md"), StandardCharsets.UTF_8);
        assertThat(protocol).contains(d.get("frame.signed")).contains(d.get("subscription.signed"))
                .contains("`" + d.get("action.input") + "`").contains("`" + d.get("action.text") + "`");
    }
}
