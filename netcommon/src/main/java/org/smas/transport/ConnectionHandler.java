package org.smas.transport;

import org.smas.protocol.Message;

/** Receives the life of TCP connections. Called on a transport thread. */
public interface ConnectionHandler {
    default void onConnect(TcpConnection connection) {
    }

    void onMessage(TcpConnection connection, Message message);

    default void onDisconnect(TcpConnection connection) {
    }
}
