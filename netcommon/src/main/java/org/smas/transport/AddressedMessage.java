package org.smas.transport;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;

/** A message to send with its recipient (inbound datagrams are {@link ReceivedDatagram}s). */
record AddressedMessage(Message message, InetSocketAddress address) {
}
