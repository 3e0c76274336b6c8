package org.smas.transport;

import java.util.concurrent.atomic.LongAdder;
import org.smas.protocol.ProtocolException;

/** The live counters behind {@link TransportStats}; shared by every channel of one transport. */
final class TransportCounters {
    final LongAdder received = new LongAdder();
    final LongAdder sent = new LongAdder();
    final LongAdder malformed = new LongAdder();
    final LongAdder oversized = new LongAdder();
    final LongAdder nonAscii = new LongAdder();
    final LongAdder unknownChannel = new LongAdder();
    final LongAdder outboundDropped = new LongAdder();
    final LongAdder sendFailures = new LongAdder();
    final LongAdder handlerErrors = new LongAdder();
    final LongAdder heartbeatsSent = new LongAdder();
    final LongAdder idleClosed = new LongAdder();

    void dropped(ProtocolException.Kind kind) {
        switch (kind) {
            case OVERSIZED -> oversized.increment();
            case NON_ASCII -> nonAscii.increment();
            case UNKNOWN_CHANNEL -> unknownChannel.increment();
            default -> malformed.increment();
        }
    }

    TransportStats snapshot() {
        return new TransportStats(received.sum(), sent.sum(), malformed.sum(), oversized.sum(), nonAscii.sum(),
                unknownChannel.sum(), outboundDropped.sum(), sendFailures.sum(), handlerErrors.sum(),
                heartbeatsSent.sum(), idleClosed.sum());
    }
}
