package org.smas.protocol;

/**
 * RCS → coach over TCP: {@code CH 7;TAG t;PQ wantedId;[NM name;][SEC secret;]}.
 *
 * @param wantedId the robot id asked for (its old one after a reconnect), or 0 for any free one
 * @param name     a display name of the RCS, or {@code null}
 * @param secret   the team secret, or {@code null}
 */
public record PermitRequest(long tag, int wantedId, String name, String secret) implements Message {
    @Override
    public int channel() {
        return Channel.RCS;
    }
}
