package org.smas.match.cli;

import java.nio.file.Path;
import org.smas.match.MatchEngineKind;
import org.smas.auth.SecretSource;
import picocli.CommandLine.Option;

/**
 * The team secret of a match's processes, as {@code smas match} and {@code smas tournament} take it. Secure by
 * default: with none of these options the processes engine makes a fresh random secret for every match.
 */
public final class SecretOptions {

    @Option(names = "--secret", paramLabel = "TEXT", description = "processes engine: the team secret every "
            + "process gets (at least 8 characters; written to a file only you can read)")
    String text;

    @Option(names = "--secret-file", paramLabel = "FILE", description = "processes engine: read the team secret "
            + "from the first line of FILE")
    Path file;

    @Option(names = "--no-secret", description = "processes engine: play unauthenticated (lab use); default: a "
            + "fresh random secret per match, in LOGDIR/team.key (mode 600)")
    boolean none;

    /** Where the secret comes from; fails on two choices at once or a bad one. */
    public SecretSource source(MatchEngineKind engine) {
        return SecretSource.fromOptions(text, file, none,
                engine == MatchEngineKind.INPROC ? SecretSource.none() : SecretSource.fresh());
    }
}
