package org.smas.match.launch;

/** The three loopback ports of one match (of one team's processes when two coached teams meet). */
public record MatchPorts(int coach, int vision, int action) {

    /** {@code base}, base+1, base+2; or three free ports when {@code base} is 0. */
    public static MatchPorts from(int base) {
        if (base == 0) {
            return new MatchPorts(Ports.freeTcpPort(), Ports.freeUdpPort(), Ports.freeUdpPort());
        }
        if (base < 1 || base > 65533) {
            throw new IllegalArgumentException("base port out of range: " + base);
        }
        return new MatchPorts(base, base + 1, base + 2);
    }

    /**
     * The east team's ports when two coached teams meet: its own coach, vision and action ports, the next three
     * after these (or three free ones when these were free ones).
     */
    public MatchPorts eastTeam() {
        boolean consecutive = vision == coach + 1 && action == coach + 2;
        return consecutive ? from(coach + 3) : from(0);
    }
}
