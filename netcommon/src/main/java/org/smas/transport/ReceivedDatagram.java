package org.smas.transport;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;

/**
 * A decoded datagram with its sender and its bytes as they arrived ({@code text[0, length)}: the decoder's scratch
 * array, valid until the next datagram of the channel is decoded, i.e. while the pipeline handles this one).
 */
record ReceivedDatagram(Message message, InetSocketAddress sender, byte[] text, int length) {
}
