package org.smas.transport;

/**
 * A snapshot of one transport's counters. Inbound drops are counted by cause; none of them stops the
 * transport.
 *
 * @param received        messages decoded and handed to the handler
 * @param sent            messages (or pre-encoded datagrams) queued for sending
 * @param malformed       inbound texts refused by the decoder (syntax, range)
 * @param oversized       inbound datagrams or lines longer than the limit
 * @param nonAscii        inbound texts with bytes that are not printable ASCII
 * @param unknownChannel  inbound messages from a channel other than 1, 2, 7
 * @param outboundDropped sends refused because the bounded outbound queue was full (or the channel closed)
 * @param sendFailures    sends that failed after queueing (encode error, socket error)
 * @param handlerErrors   exceptions thrown by the application's handler (caught and logged)
 * @param heartbeatsSent  heartbeats written on idle TCP connections
 * @param idleClosed      TCP connections closed because the peer stayed silent too long
 */
public record TransportStats(long received, long sent, long malformed, long oversized, long nonAscii,
                             long unknownChannel, long outboundDropped, long sendFailures, long handlerErrors,
                             long heartbeatsSent, long idleClosed) {

    /** All inbound drops together. */
    public long inboundDropped() {
        return malformed + oversized + nonAscii + unknownChannel;
    }
}
