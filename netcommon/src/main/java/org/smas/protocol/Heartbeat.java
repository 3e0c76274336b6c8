package org.smas.protocol;

/** {@code CH c;TAG t;HB;}: keeps an idle TCP connection alive (idle connections time out). */
public record Heartbeat(int channel, long tag) implements Message {
}
