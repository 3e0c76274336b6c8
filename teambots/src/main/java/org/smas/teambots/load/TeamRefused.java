package org.smas.teambots.load;

import java.util.List;

/** A team that cannot play: it needs classes or members the API does not provide, or cannot be created. */
public final class TeamRefused extends Exception {
    private static final long serialVersionUID = 1L;

    private final transient List<String> missing;

    public TeamRefused(String team, List<String> missing) {
        super("team " + team + " refused: " + String.join("; ", missing));
        this.missing = List.copyOf(missing);
    }

    /** What is missing, one name a line, e.g. {@code method EDU.gatech.cc.is.util.Vec2.octant()I}. */
    public List<String> missing() {
        return missing;
    }
}
