package org.smas.transport.fault;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;
import org.smas.transport.MessageHandler;

/** Inbound faults on a UDP socket: every received message reaches the real handler through a {@link FaultInjector}. */
public final class FaultyMessageHandler implements MessageHandler {
    private final MessageHandler target;
    private final FaultInjector faults;

    public FaultyMessageHandler(MessageHandler target, FaultInjector faults) {
        this.target = target;
        this.faults = faults;
    }

    @Override
    public void onMessage(Message message, InetSocketAddress sender) {
        faults.submit(() -> target.onMessage(message, sender));
    }

    public FaultInjector faults() {
        return faults;
    }
}
