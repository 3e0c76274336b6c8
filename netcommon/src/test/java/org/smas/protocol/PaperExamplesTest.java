package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;

/** Every message printed in the source design decodes, and means what the design says it means. */
class PaperExamplesTest {
    private final ProtocolCodec codec = new ProtocolCodec();

    /** testdata/protocol/paper-examples.txt, put on the test classpath by the pom. */
    static List<String> exampleLines() throws IOException {
        try (InputStream in = PaperExamplesTest.class.getResourceAsStream("/testdata/protocol/paper-examples.txt")) {
            if (in == null) {
                throw new IOException("testdata/protocol/paper-examples.txt is not on the test classpath");
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8).lines()
                    .filter(l -> !l.isBlank() && !l.startsWith("#"))
                    .collect(Collectors.toList());
        }
    }

    @Test
    void everyLineDecodesAndReencodesToAnEqualMessage() throws Exception {
        List<String> lines = exampleLines();
        assertThat(lines).hasSize(6);
        for (String line : lines) {
            Message m = codec.decode(line);
            assertThat(codec.decode(codec.encode(m))).as(line).isEqualTo(m);
        }
        assertThat(codec.unknownPieces()).isZero();
    }

    @Test
    void theVisionFrameHoldsBallAndTenRobots() throws Exception {
        VisionFrame f = (VisionFrame) codec.decode(exampleLines().get(0));
        assertThat(f.tag()).isEqualTo(1);
        assertThat(f.scoreWest()).isZero();
        assertThat(f.scoreEast()).isZero();
        assertThat(f.objects()).hasSize(11);
        assertThat(f.object(ObjectIds.BALL)).isEqualTo(new SeenObject(5, 3, 0.0, 0.0, 0.0));
        // the double space before the heading is only white space
        assertThat(f.object(7)).isEqualTo(new SeenObject(7, 1, 0.5, -0.25, 0.18556932891554936));
        assertThat(f.object(15)).isEqualTo(
                new SeenObject(15, 2, 0.6457529654761074, -0.49851248604952275, 2.804697208964362));
        assertThat(f.tick()).isEqualTo(-1);
        assertThat(f.sentMicros()).isEqualTo(-1);
        assertThat(f.state()).isNull();
        assertThat(f.lockstep()).isFalse();
    }

    @Test
    void theCoachInstructionsMeanPassCatchAssistAndGoalie() throws Exception {
        CoachInstruction pass = (CoachInstruction) codec.decode(exampleLines().get(1));
        assertThat(pass.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_ASSIST, 7));
        assertThat(pass.forRobot(9)).isEqualTo(new PlayerInstruction(9, Strategy.PASS, 7));
        assertThat(pass.forRobot(7)).isEqualTo(new PlayerInstruction(7, Strategy.CATCH_PASS, 9));
        CoachInstruction goalie = (CoachInstruction) codec.decode(exampleLines().get(2));
        assertThat(goalie.tag()).isEqualTo(123);
        assertThat(goalie.team()).isNull();
        assertThat(goalie.players()).containsExactly(new PlayerInstruction(7, Strategy.GOALIE, 0));
    }

    @Test
    void theActionsDecodeInBothForms() throws Exception {
        List<String> lines = exampleLines();
        assertThat(codec.decode(lines.get(3))).isEqualTo(new RobotAction(4, 9, 0.5477148459690647, 1.0, 10, -1));
        assertThat(codec.decode(lines.get(4))).isEqualTo(new CodedAction(123, 6, ActionOp.CODE_KEEP));
        RobotAction kick = (RobotAction) codec.decode(lines.get(5));
        assertThat(kick.kick()).isTrue();
        assertThat(kick.steer()).isEqualTo(0.0);
        assertThat(kick.speed()).isEqualTo(1.0);
    }
}
