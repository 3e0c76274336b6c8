package org.smas.protocol;

/** Receives encoded message bytes (ASCII), e.g. {@code byteBuf::writeBytes}. */
@FunctionalInterface
public interface AsciiSink {
    void write(byte[] bytes, int offset, int length);
}
