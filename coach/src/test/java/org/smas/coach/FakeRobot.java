package org.smas.coach;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.Message;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PermitRequest;
import org.smas.transport.ConnectionHandler;
import org.smas.transport.TcpClientTransport;
import org.smas.transport.TcpConnection;

/** A robot control system reduced to its permit conversation: connects, asks, keeps what the coach says. */
final class FakeRobot implements AutoCloseable {
    final List<Message> received = new CopyOnWriteArrayList<>();
    private final TcpClientTransport tcp;
    private boolean closed;

    FakeRobot(int coachPort) throws IOException {
        tcp = TcpClientTransport.connect("127.0.0.1", coachPort, new ConnectionHandler() {
            @Override
            public void onMessage(TcpConnection connection, Message message) {
                received.add(message);
            }
        });
    }

    FakeRobot ask(int wantedId) {
        tcp.send(new PermitRequest(1, wantedId, "fake", null));
        return this;
    }

    PermitGrant grant() {
        return (PermitGrant) received.stream().filter(m -> m instanceof PermitGrant).findFirst().orElse(null);
    }

    List<CoachInstruction> instructions() {
        return received.stream().filter(m -> m instanceof CoachInstruction).map(m -> (CoachInstruction) m).toList();
    }

    @Override
    public void close() {
        if (!closed) {
            closed = true;
            tcp.close();
        }
    }
}
