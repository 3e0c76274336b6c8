package org.smas.transport;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;

/** Receives decoded UDP messages with their sender address. Called on a transport thread. */
@FunctionalInterface
public interface MessageHandler {
    void onMessage(Message message, InetSocketAddress sender);
}
