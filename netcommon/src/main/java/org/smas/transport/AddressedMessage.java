package org.smas.transport;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;

/** A message with its datagram peer: the sender inbound, the recipient outbound. */
record AddressedMessage(Message message, InetSocketAddress address) {
}
