package org.smas.protocol;

/** Coach → RCS: {@code CH 2;TAG t;PD reason [text];} — no permit, with a {@link DeclineReason} code. */
public record PermitDecline(long tag, int reason, String text) implements Message {
    @Override
    public int channel() {
        return Channel.COACH;
    }
}
