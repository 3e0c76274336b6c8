package org.smas.tests.system;

import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** A recorded match log read back: per tick the frame and the actions applied after it. */
record MatchLog(List<Tick> ticks) {

    record Tick(VisionFrame frame, List<RobotAction> actions) {
    }

    static MatchLog read(Path file) throws IOException, ProtocolException {
        ProtocolCodec codec = new ProtocolCodec();
        List<Tick> ticks = new ArrayList<>();
        VisionFrame frame = null;
        List<RobotAction> actions = new ArrayList<>();
        for (String line : Files.readAllLines(file)) {
            if (line.isBlank() || line.startsWith("#")) {
                continue;
            }
            Message m = codec.decode(line);
            if (m instanceof VisionFrame f) {
                if (frame != null) {
                    ticks.add(new Tick(frame, List.copyOf(actions)));
                }
                frame = f;
                actions.clear();
            } else if (m instanceof RobotAction a) {
                actions.add(a);
            }
        }
        if (frame != null) {
            ticks.add(new Tick(frame, List.copyOf(actions)));
        }
        return new MatchLog(ticks);
    }
}
