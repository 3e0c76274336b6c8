package org.smas.transport;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;

/**
 * A {@link MessageHandler} that also sees each datagram's bytes as they arrived, e.g. to check a MAC over them
 * instead of encoding the decoded message again. A {@link UdpTransport} calls {@link #onDatagram} instead of
 * {@link #onMessage} for it.
 */
public interface DatagramHandler extends MessageHandler {
    /**
     * @param text   the datagram's bytes, {@code [0, length)}; the array is the transport's own and is valid only
     *               during this call
     * @param length how many bytes the datagram has
     */
    void onDatagram(Message message, InetSocketAddress sender, byte[] text, int length);
}
