package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.smas.protocol.ProtocolException.Kind;

class ProtocolCodecTest {
    private final ProtocolCodec codec = new ProtocolCodec();

    private ProtocolException refused(String text) {
        try {
            Message m = codec.decode(text);
            throw new AssertionError("decoded " + m + " from " + text);
        } catch (ProtocolException e) {
            return e;
        }
    }

    @Nested
    class CanonicalText {
        @Test
        void visionFrameWithEveryExtension() {
            VisionFrame f = new VisionFrame(42, 1, 2, List.of(new SeenObject(5, 3, 0.25, -0.5, 0.0),
                    new SeenObject(6, 1, -1.2, 0.0, 3.141592653589793)), 1200, 1_700_000_000_000_000L,
                    GameState.RUNNING, true);
            assertThat(codec.encode(f)).isEqualTo(
                    "CH 1;TAG 42;SCR 1 2;GM 1;TK 1200 1700000000000000 1;ID 5 3 0.25 -0.5 0.0;"
                            + "ID 6 1 -1.2 0.0 3.141592653589793;");
        }

        @Test
        void visionFrameWithoutExtensionsIsThePaperForm() {
            VisionFrame f = new VisionFrame(1, 0, 0, List.of(new SeenObject(5, 3, 0, 0, 0)), -1, -1, null, false);
            assertThat(codec.encode(f)).isEqualTo("CH 1;TAG 1;SCR 0 0;ID 5 3 0.0 0.0 0.0;");
        }

        @Test
        void coachInstruction() {
            CoachInstruction c = new CoachInstruction(4, 17, new TeamStrategy(5, 7),
                    List.of(new PlayerInstruction(9, 3, 7), new PlayerInstruction(7, 5, 9)));
            assertThat(codec.encode(c)).isEqualTo("CH 2;TAG 4;FR 17;GS 5 7;ID 9 3 7;ID 7 5 9;");
            assertThat(codec.encode(new CoachInstruction(5, -1, null, List.of()))).isEqualTo("CH 2;TAG 5;");
        }

        @Test
        void supportSpots() throws ProtocolException {
            CoachInstruction c = new CoachInstruction(6, 20, new TeamStrategy(5, 8), List.of(),
                    List.of(new SupportSpot(9, 0.45, -0.3), new SupportSpot(7, 1.0, 0.25)));
            assertThat(codec.encode(c)).isEqualTo("CH 2;TAG 6;FR 20;GS 5 8;SP 9 0.45 -0.3;SP 7 1.0 0.25;");
            CoachInstruction read = (CoachInstruction) codec.decode("CH 2;TAG 6;SP 9 0.45 -0.3;");
            assertThat(read.spotFor(9)).isEqualTo(new SupportSpot(9, 0.45, -0.3));
            assertThat(read.spotFor(7)).isNull();
        }

        @Test
        void actionsInBothForms() {
            assertThat(codec.encode(new RobotAction(4, 9, 0.5477148459690647, 1.0, 10, -1)))
                    .isEqualTo("CH 7;TAG 4;ID 9 0.5477148459690647 1.0 10;");
            assertThat(codec.encode(new RobotAction(4, 9, -1.5, 0.75, 11, 830, 7)))
                    .isEqualTo("CH 7;TAG 4;ID 9 -1.5 0.75 11;DT 830;PS 7;");
            assertThat(codec.encode(new CodedAction(123, 6, 2))).isEqualTo("CH 7;TAG 123;ID 6 2;");
        }

        @Test
        void permitMessages() {
            assertThat(codec.encode(new PermitRequest(1, 0, null, null))).isEqualTo("CH 7;TAG 1;PQ 0;");
            assertThat(codec.encode(new PermitRequest(2, 8, "rcs-b", "k3y"))).isEqualTo("CH 7;TAG 2;PQ 8;NM rcs-b;SEC k3y;");
            assertThat(codec.encode(new PermitGrant(3, 8, Side.WEST, CoordinationMode.SYNCHRONIZED,
                    new Endpoint("192.168.1.10", 40001), new Endpoint("sim.lan", 40002))))
                    .isEqualTo("CH 2;TAG 3;PG 8 1 1;VS 192.168.1.10 40001;SIM sim.lan 40002;");
            assertThat(codec.encode(new PermitDecline(4, DeclineReason.TEAM_FULL, "all five ids are held")))
                    .isEqualTo("CH 2;TAG 4;PD 1 all five ids are held;");
            assertThat(codec.encode(new PermitDecline(4, DeclineReason.MALFORMED, ""))).isEqualTo("CH 2;TAG 4;PD 4;");
        }

        @Test
        void subscriptionHeartbeatGameState() {
            assertThat(codec.encode(new VisionSubscription(7, 1, 50123, 9, true))).isEqualTo("CH 7;TAG 1;SUB 50123 9;");
            assertThat(codec.encode(new VisionSubscription(2, 2, 50124, 0, true))).isEqualTo("CH 2;TAG 2;SUB 50124;");
            assertThat(codec.encode(new VisionSubscription(2, 3, 50124, 0, false))).isEqualTo("CH 2;TAG 3;UNSUB 50124;");
            assertThat(codec.encode(new Heartbeat(7, 9))).isEqualTo("CH 7;TAG 9;HB;");
            assertThat(codec.encode(new GameStateChange(10, GameState.PAUSED))).isEqualTo("CH 1;TAG 10;GM 2;");
        }

        @Test
        void doublesUseTheShortestRoundTripTextWithExponentsOutsideTheUsualRange() {
            assertThat(codec.encode(new RobotAction(1, 6, 1.0E-5, 1.0E7, 10, -1))).isEqualTo("CH 7;TAG 1;ID 6 1.0E-5 1.0E7 10;");
            assertThat(codec.encode(new RobotAction(1, 6, 0.001, 9999999.0, 10, -1))).isEqualTo("CH 7;TAG 1;ID 6 0.001 9999999.0 10;");
            assertThat(codec.encode(new RobotAction(1, 6, -0.0, 1.2246467991473532E-16, 10, -1)))
                    .isEqualTo("CH 7;TAG 1;ID 6 -0.0 1.2246467991473532E-16 10;");
            // 2^-1074 and the largest double
            assertThat(codec.encode(new RobotAction(1, 6, Double.MIN_VALUE, Double.MAX_VALUE, 10, -1)))
                    .isEqualTo("CH 7;TAG 1;ID 6 4.9E-324 1.7976931348623157E308 10;");
        }

        @Test
        void encoderRefusesWhatTheDecoderWouldRefuse() {
            assertThatThrownBy(() -> codec.encode(new RobotAction(1, 6, Double.NaN, 1, 10, -1)))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("finite");
            assertThatThrownBy(() -> codec.encode(new RobotAction(1, 4, 0, 1, 10, -1)))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("robot id");
            assertThatThrownBy(() -> codec.encode(new RobotAction(1, 6, 0, 1, 12, -1)))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("op");
            assertThatThrownBy(() -> codec.encode(new PermitRequest(1, 0, "two words", null)))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("name");
            assertThatThrownBy(() -> codec.encode(new PermitDecline(1, 1, "a;b")))
                    .isInstanceOf(IllegalArgumentException.class);
            assertThatThrownBy(() -> codec.encode(new VisionFrame(1, 0, 0, List.of(new SeenObject(6, 2, 0, 0, 0)),
                    -1, -1, null, false))).isInstanceOf(IllegalArgumentException.class).hasMessageContaining("flag");
            assertThatThrownBy(() -> codec.encode(new Heartbeat(3, 1)))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("channel");
        }
    }

    @Nested
    class LenientReading {
        @Test
        void extraWhiteSpaceTabsAndLineEndsAreOnlySeparators() throws Exception {
            Message m = codec.decode("  CH\t7 ;  TAG 4 ;ID   9  0.5   1.0\t10 ;\r\n");
            assertThat(m).isEqualTo(new RobotAction(4, 9, 0.5, 1.0, 10, -1));
        }

        @Test
        void theFinalSemicolonIsOptional() throws Exception {
            assertThat(codec.decode("CH 7;TAG 4;ID 9 0.5 1.0 10")).isEqualTo(new RobotAction(4, 9, 0.5, 1.0, 10, -1));
            assertThat(codec.decode("CH 2;TAG 1;PD 1 team full")).isEqualTo(new PermitDecline(1, 1, "team full"));
        }

        @ParameterizedTest
        @CsvSource({"1e-5, 1.0E-5", "1E+7, 1.0E7", ".5, 0.5", "5., 5.0", "+2.5, 2.5", "-0, -0.0",
                "0.000000000000000000000000000001, 1.0E-30", "123456789012345678901234567890, 1.2345678901234568E29",
                "2.2250738585072011e-308, 2.225073858507201E-308", "1e-400, 0.0"})
        void numbersInEveryCommonSpelling(String text, double expected) throws Exception {
            RobotAction a = (RobotAction) codec.decode("CH 7;TAG 1;ID 6 " + text + " 1 10;");
            assertThat(Double.doubleToRawLongBits(a.steer())).isEqualTo(Double.doubleToRawLongBits(expected));
        }

        @Test
        void unknownPiecesAreSkippedAndCounted() throws Exception {
            long before = codec.unknownPieces();
            Message m = codec.decode("CH 1;TAG 3;SCR 1 0;XY 1 2 3;ID 5 3 0 0 0;WIND 0.3 north;");
            assertThat(m).isEqualTo(new VisionFrame(3, 1, 0, List.of(new SeenObject(5, 3, 0, 0, 0)), -1, -1, null, false));
            assertThat(codec.unknownPieces() - before).isEqualTo(2);
            // also before the piece that decides the message type
            assertThat(codec.decode("CH 7;TAG 3;V2 x;ID 6 0;")).isEqualTo(new CodedAction(3, 6, 0));
            assertThat(codec.unknownPieces() - before).isEqualTo(3);
        }

        @Test
        void aPieceFromAnotherMessageTypeIsSkippedToo() throws Exception {
            assertThat(codec.decode("CH 2;TAG 3;ID 7 0 0;PG 7 1 1;"))
                    .isEqualTo(new CoachInstruction(3, -1, null, List.of(new PlayerInstruction(7, 0, 0))));
        }

        @Test
        void idMeansAnObjectOnChannel1APlayerOnChannel2AndAnActionOnChannel7() throws Exception {
            assertThat(codec.decode("CH 1;TAG 1;SCR 0 0;ID 9 1 0.1 0.2 0.3;")).isInstanceOf(VisionFrame.class);
            assertThat(codec.decode("CH 2;TAG 1;ID 9 1 0;")).isInstanceOf(CoachInstruction.class);
            assertThat(codec.decode("CH 7;TAG 1;ID 9 1;")).isInstanceOf(CodedAction.class);
            assertThat(codec.decode("CH 7;TAG 1;ID 9 0.1 1 10;")).isInstanceOf(RobotAction.class);
        }

        @Test
        void tkWithoutTheClockFieldMeansRealTime() throws Exception {
            VisionFrame f = (VisionFrame) codec.decode("CH 1;TAG 1;SCR 0 0;TK 5 99;");
            assertThat(f.tick()).isEqualTo(5);
            assertThat(f.sentMicros()).isEqualTo(99);
            assertThat(f.lockstep()).isFalse();
        }

        @Test
        void subscriptionsAndHeartbeatsComeOnAnyChannel() throws Exception {
            assertThat(codec.decode("CH 1;TAG 1;HB;")).isEqualTo(new Heartbeat(1, 1));
            assertThat(codec.decode("CH 2;TAG 1;SUB 4000;")).isEqualTo(new VisionSubscription(2, 1, 4000, 0, true));
            assertThat(codec.decode("CH 7;TAG 1;UNSUB 4000 6;")).isEqualTo(new VisionSubscription(7, 1, 4000, 6, false));
        }

        @Test
        void aDeclineKeepsItsFreeTextButNotTheSurroundingSpace() throws Exception {
            assertThat(codec.decode("CH 2;TAG 1;PD 3   id 7 is held  ;")).isEqualTo(new PermitDecline(1, 3, "id 7 is held"));
            assertThat(codec.decode("CH 2;TAG 1;PD 3;")).isEqualTo(new PermitDecline(1, 3, ""));
        }
    }

    @Nested
    class Refusals {
        @Test
        void badPrefixSaysWhereItIs() {
            ProtocolException e = refused("CX 1;TAG 1;HB;");
            assertThat(e.kind()).isEqualTo(Kind.MALFORMED);
            assertThat(e.piece()).isZero();
            assertThat(e.column()).isEqualTo(1);
            assertThat(e.getMessage()).contains("expected CH");
            e = refused("CH 1;TAG 1;SCR 0 0;id 5 3 0 0 0;");
            assertThat(e.piece()).isEqualTo(3);
            assertThat(e.column()).isEqualTo(20);
            e = refused("CH 1;TAG 1;HB;;");
            assertThat(e.getMessage()).contains("empty piece");
            assertThat(e.piece()).isEqualTo(3);
        }

        @Test
        void missingTagOrField() {
            assertThat(refused("CH 1;").getMessage()).contains("missing TAG");
            ProtocolException e = refused("CH 1;TAG 1;SCR 0 0;ID 5 3 0.0 0.0;");
            assertThat(e.getMessage()).contains("missing field 'heading'");
            assertThat(e.piece()).isEqualTo(3);
            assertThat(e.column()).isEqualTo(34);
            assertThat(refused("CH 7;TAG 1;ID 9 0.5 1.0;").getMessage()).contains("2 fields").contains("got 3");
            assertThat(refused("CH 2;TAG 1;PG 7 1 1;VS h 1;").getMessage()).contains("SIM");
        }

        @Test
        void extraField() {
            ProtocolException e = refused("CH 1;TAG 1;SCR 0 0 0;");
            assertThat(e.getMessage()).contains("extra field");
            assertThat(e.column()).isEqualTo(20);
        }

        @ParameterizedTest
        @ValueSource(strings = {"NaN", "Infinity", "-Infinity", "1e999", "0x1p3", "1.2.3", "1e", "-", "abc", "1,5", "1f"})
        void nonNumericOrNonFiniteNumbers(String number) {
            ProtocolException e = refused("CH 7;TAG 1;ID 6 " + number + " 1 10;");
            assertThat(e.kind()).isEqualTo(Kind.MALFORMED);
            assertThat(e.piece()).isEqualTo(2);
            assertThat(e.column()).isBetween(17, 17 + number.length());
        }

        @Test
        void integersMustBeIntegers() {
            assertThat(refused("CH 7;TAG 1.5;HB;").getMessage()).contains("tag is not an integer");
            assertThat(refused("CH 7;TAG 99999999999999999999;HB;").getMessage()).contains("out of range");
            assertThat(refused("CH 7;TAG -1;HB;").getMessage()).contains("out of range");
        }

        @Test
        void idsFlagsAndCodesOutOfRange() {
            assertThat(refused("CH 1;TAG 1;SCR 0 0;ID 16 2 0 0 0;").getMessage()).contains("object id 16 out of range");
            assertThat(refused("CH 1;TAG 1;SCR 0 0;ID 6 4 0 0 0;").getMessage()).contains("flag 4 out of range");
            assertThat(refused("CH 1;TAG 1;SCR 0 0;ID 6 2 0 0 0;").getMessage()).contains("does not match");
            assertThat(refused("CH 1;TAG 1;SCR 0 0;ID 6 1 0 0 0;ID 6 1 0 0 0;").getMessage()).contains("twice");
            assertThat(refused("CH 2;TAG 1;ID 5 0 0;").getMessage()).contains("robot id 5 out of range");
            assertThat(refused("CH 2;TAG 1;ID 6 256 0;").getMessage()).contains("strategy 256");
            assertThat(refused("CH 7;TAG 1;ID 6 0.1 1 12;").getMessage()).contains("op 12");
            assertThat(refused("CH 7;TAG 1;ID 6 3;").getMessage()).contains("action code 3");
            assertThat(refused("CH 7;TAG 1;PQ 5;").getMessage()).contains("wanted id 5");
            assertThat(refused("CH 2;TAG 1;PG 12 1 1;VS h 1;SIM h 2;").getMessage()).contains("side 1");
            assertThat(refused("CH 1;TAG 1;GM 4;").getMessage()).contains("game state 4");
            assertThat(refused("CH 7;TAG 1;SUB 0;").getMessage()).contains("port 0");
            assertThat(refused("CH 7;TAG 1;SUB 70000;").getMessage()).contains("port 70000");
        }

        @Test
        void unknownChannelHasItsOwnKind() {
            ProtocolException e = refused("CH 3;TAG 1;HB;");
            assertThat(e.kind()).isEqualTo(Kind.UNKNOWN_CHANNEL);
            assertThat(e.column()).isEqualTo(4);
        }

        @Test
        void aPieceThatCannotStartAMessageOnItsChannel() {
            assertThat(refused("CH 7;TAG 1;SCR 0 0;").getMessage()).contains("piece SCR does not start a message on channel 7");
            assertThat(refused("CH 1;TAG 1;PQ 0;").getMessage()).contains("channel 1");
            assertThat(refused("CH 1;TAG 1;").getMessage()).contains("no content");
            assertThat(refused("").getMessage()).contains("empty message");
            assertThat(refused("   \r\n").getMessage()).contains("empty message");
        }

        @Test
        void oversizedMessages() {
            ProtocolCodec small = new ProtocolCodec(64);
            String text = "CH 1;TAG 1;SCR 0 0;" + "ID 5 3 0.0 0.0 0.0;".repeat(3);
            try {
                small.decode(text);
                throw new AssertionError("accepted " + text.length() + " characters");
            } catch (ProtocolException e) {
                assertThat(e.kind()).isEqualTo(Kind.OVERSIZED);
                assertThat(e.column()).isEqualTo(65);
            }
        }

        @Test
        void nonAsciiAndControlCharactersAnywhere() {
            ProtocolException e = refused("CH 7;TAG 1;PQ 0;NM caf\u00e9;");
            assertThat(e.kind()).isEqualTo(Kind.NON_ASCII);
            assertThat(e.piece()).isEqualTo(3);
            assertThat(e.column()).isEqualTo(23);
            assertThat(refused("CH 7;TAG 1;ID 6 0.5\u0000 1 10;").kind()).isEqualTo(Kind.NON_ASCII);
            assertThat(refused("CH 1;TAG 1;SCR 0 0;XY \u00ff;").kind()).isEqualTo(Kind.NON_ASCII);
            assertThat(refused("CH 2;TAG 1;PD 1 \u2014;").kind()).isEqualTo(Kind.NON_ASCII);
            assertThat(refused("\u00c7H 1;TAG 1;HB;").kind()).isEqualTo(Kind.NON_ASCII);
        }

        @Test
        void duplicatedSingletonPieces() {
            assertThat(refused("CH 2;TAG 1;GS 5 7;GS 5 8;").getMessage()).contains("GS appears twice");
            assertThat(refused("CH 2;TAG 1;SP 7 0 0;SP 7 1 1;").getMessage()).contains("two support spots");
            assertThat(refused("CH 2;TAG 1;SP 7 0;").getMessage()).contains("y");
            assertThat(refused("CH 1;TAG 1;SCR 0 0;TK 1 1 0;TK 1 1 0;").getMessage()).contains("TK appears twice");
            assertThat(refused("CH 7;TAG 1;PQ 0;NM a;NM b;").getMessage()).contains("NM appears twice");
        }

        @Test
        void nullText() {
            assertThat(refused(null).getMessage()).contains("no text");
        }
    }
}
