package org.smas.teambots;

import java.nio.file.Files;
import java.nio.file.Path;
import org.smas.teambots.host.TeamBotsTeam;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;

/** Our own API teams, compiled by the build into {@code target/teams}. */
public final class Teams {
    public static final Path FOLDER = Path.of("target", "teams");
    public static final String MAN_MARKING = "smasteams.ManMarking";
    public static final String FAST_BREAK = "smasteams.FastBreak";
    public static final String PACKED_DEFENCE = "smasteams.PackedDefence";
    /** Not a style: a chaser that prints, for where a team's console output goes. */
    public static final String COMMENTATOR = "smasteams.Commentator";

    private Teams() {
    }

    public static TeamBotsTeam own(String className) throws TeamRefused {
        if (!Files.isDirectory(FOLDER)) {
            throw new IllegalStateException("build the teams first (mvn package compiles them into " + FOLDER + ")");
        }
        return TeamBotsTeam.load(TeamPath.parse(FOLDER.toString()), className);
    }
}
