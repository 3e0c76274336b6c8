package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;

/** Properties over random valid messages and random or mutated text. */
class CodecPropertiesTest {
    private final ProtocolCodec codec = new ProtocolCodec();

    @Provide
    Arbitrary<Message> messages() {
        return MessageArbitraries.messages();
    }

    @Property(tries = 300)
    void encodeThenDecodeIsTheIdentity(@ForAll("messages") Message m) throws ProtocolException {
        String text = codec.encode(m);
        assertThat(codec.decode(text)).isEqualTo(m);
        // the canonical text is a fixed point
        assertThat(codec.encode(codec.decode(text))).isEqualTo(text);
    }

    @Property(tries = 200)
    void peersMayAddWhiteSpaceAndDropTheFinalSemicolon(@ForAll("messages") Message m,
                                                        @ForAll @IntRange(min = 1, max = 3) int spaces)
            throws ProtocolException {
        String pad = " ".repeat(spaces);
        String text = codec.encode(m);
        String loose = pad + text.replace(";", pad + ";" + pad).replace(" ", pad + "\t").trim();
        loose = loose.substring(0, loose.lastIndexOf(';'));
        assertThat(codec.decode(loose)).isEqualTo(m);
    }

    @Property(tries = 200)
    void unknownPiecesAnywhereAfterTheTagChangeNothing(@ForAll("messages") Message m,
                                                        @ForAll @IntRange(min = 2, max = 30) int after)
            throws ProtocolException {
        String text = codec.encode(m);
        int at = 0;
        for (int piece = 0; piece < after; piece++) {
            int semicolon = text.indexOf(';', at);
            if (semicolon < 0) {
                break;
            }
            at = semicolon + 1;
        }
        String extended = text.substring(0, at) + "ZZ 1 two 3.0;" + text.substring(at);
        long before = codec.unknownPieces();
        assertThat(codec.decode(extended)).isEqualTo(m);
        assertThat(codec.unknownPieces() - before).isEqualTo(1);
    }

    @Provide
    Arbitrary<String> randomText() {
        return Arbitraries.oneOf(
                Arbitraries.strings().ofMaxLength(200),
                Arbitraries.strings().withChars("CHTAGSCRIDPQGMTK0123456789 ;.-eE\t").ofMaxLength(120),
                Arbitraries.strings().withCharRange(' ', '~').ofMaxLength(200));
    }

    @Property(tries = 600)
    void randomTextIsDecodedOrRefusedWithAProtocolError(@ForAll("randomText") String text) {
        decodeOrRefuse(text);
    }

    @Provide
    Arbitrary<String> mutated() {
        Arbitrary<Integer> kinds = Arbitraries.integers().between(0, 4);
        Arbitrary<Character> chars = Arbitraries.oneOf(Arbitraries.chars().range((char) 0, (char) 255),
                Arbitraries.of(';', ' ', '-', '.', 'e', '9', '0', 'E', '\n'));
        return Combinators.combine(messages(), kinds.list().ofMinSize(1).ofMaxSize(4), chars.list().ofSize(4),
                        Arbitraries.integers().between(0, 10_000).list().ofSize(4))
                .as((m, ops, cs, positions) -> {
                    StringBuilder sb = new StringBuilder(codec.encode(m));
                    for (int i = 0; i < ops.size(); i++) {
                        int at = sb.length() == 0 ? 0 : positions.get(i) % sb.length();
                        switch (ops.get(i)) {
                            case 0 -> sb.insert(at, cs.get(i));
                            case 1 -> { if (sb.length() > 0) sb.deleteCharAt(at); }
                            case 2 -> { if (sb.length() > 0) sb.setCharAt(at, cs.get(i)); }
                            case 3 -> sb.setLength(at);
                            default -> sb.insert(at, sb.substring(at, Math.min(sb.length(), at + 12)));
                        }
                    }
                    return sb.toString();
                });
    }

    @Property(tries = 600)
    void mutatedMessagesAreDecodedOrRefusedWithAProtocolError(@ForAll("mutated") String text) {
        decodeOrRefuse(text);
    }

    @Property(tries = 50)
    void oversizedTextIsRefusedAsOversized(@ForAll @Size(min = 1, max = 3) java.util.List<@IntRange(min = 1, max = 5000) Integer> extra) {
        ProtocolCodec small = new ProtocolCodec(100);
        String text = "CH 2;TAG 1;PD 1 " + "x".repeat(100 + extra.get(0)) + ";";
        try {
            small.decode(text);
            throw new AssertionError("accepted");
        } catch (ProtocolException e) {
            assertThat(e.kind()).isEqualTo(ProtocolException.Kind.OVERSIZED);
        }
    }

    private void decodeOrRefuse(String text) {
        try {
            Message m = codec.decode(text);
            // whatever decodes re-encodes to text that decodes to the same message
            assertThat(codec.decode(codec.encode(m))).isEqualTo(m);
        } catch (ProtocolException e) {
            assertThat(e.piece()).isNotNegative();
            assertThat(e.column()).isBetween(1, text.length() + 1);
            assertThat(e.getMessage()).contains("piece " + e.piece()).contains("column " + e.column());
        }
    }
}
