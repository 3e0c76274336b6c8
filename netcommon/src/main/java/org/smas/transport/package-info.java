/**
 * Netty transports for protocol messages: {@link org.smas.transport.UdpTransport} (one message per
 * datagram), {@link org.smas.transport.TcpServerTransport} and {@link org.smas.transport.TcpClientTransport}
 * (one message per line). Each pipeline is a row of small handlers — framing, ASCII check, decoding,
 * encoding, keep-alive, the application, error accounting — and every drop is counted in
 * {@link org.smas.transport.TransportStats} and logged at a limited rate with the sender's address.
 */
package org.smas.transport;
