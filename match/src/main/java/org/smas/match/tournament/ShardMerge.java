package org.smas.match.tournament;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * The {@code merge} subcommand of a sharded run ({@code smas tournament merge}, {@code smas league merge}):
 * {@code --out DIR SHARD_DIR...}. Refuses an output folder that already holds a run and shards that do not make
 * one run (another plan, another shard count, a shard twice, a shard missing), naming why, with exit 2; then
 * writes the merged run as one unsharded run would have.
 *
 * @param <S> one shard's results, as read back from its folder
 */
public abstract class ShardMerge<S> implements Callable<Integer> {
    @Option(names = "--out", paramLabel = "DIR", required = true, description = "the merged run's folder")
    Path out;

    @Parameters(paramLabel = "SHARD_DIR", arity = "1..*", description = "the shards' --out folders")
    List<Path> dirs;

    /** What a run is called: {@code league} for {@code smas league merge}. */
    private final String run;
    /** The parent command's streams, which the merged run's table and the refusals go to. */
    protected final PrintStream stdout;
    protected final PrintStream stderr;

    protected ShardMerge(String run, PrintStream stdout, PrintStream stderr) {
        this.run = Objects.requireNonNull(run);
        this.stdout = Objects.requireNonNull(stdout);
        this.stderr = Objects.requireNonNull(stderr);
    }

    /** The subcommand as its messages name it. */
    protected final String command() {
        return "smas " + run + " merge";
    }

    /** The file that marks a folder holding a run. */
    protected abstract String planFile();

    /** The results of the shard in {@code dir}; refuses a folder that is not a finished shard. */
    protected abstract S load(Path dir) throws IOException;

    /** What every shard of one run has in common: its plan without the shard. */
    protected abstract Object plan(S shard);

    protected abstract Shard shard(S shard);

    /** Writes the merged run of {@code shards} (all of them, in shard order) to {@code out}; the exit code. */
    protected abstract int write(Path out, List<S> shards) throws IOException;

    @Override
    public final Integer call() throws IOException {
        List<S> shards;
        try {
            if (Files.exists(out.resolve(planFile()))) {
                throw new IllegalArgumentException(out + " already holds a " + run + "; give another --out");
            }
            shards = oneRun();
        } catch (IllegalArgumentException e) {
            stderr.println(command() + ": " + e.getMessage());
            return CommandLine.ExitCode.USAGE;
        }
        return write(out, shards);
    }

    /** The shards, in shard order, when they make one run. */
    private List<S> oneRun() throws IOException {
        TreeMap<Integer, S> byIndex = new TreeMap<>();
        Map<Integer, Path> where = new TreeMap<>();
        S first = null;
        for (Path d : dirs) {
            S s = load(d);
            if (first == null) {
                first = s;
            } else if (!plan(s).equals(plan(first))) {
                throw new IllegalArgumentException(d + " is a different " + run + " from " + dirs.get(0));
            } else if (shard(s).count() != shard(first).count()) {
                throw new IllegalArgumentException(d + " is shard " + shard(s) + ", the others are of "
                        + shard(first).count());
            }
            int k = shard(s).index();
            if (byIndex.putIfAbsent(k, s) != null) {
                throw new IllegalArgumentException("shard " + shard(s) + " given twice: " + where.get(k) + " and " + d);
            }
            where.put(k, d);
        }
        List<String> missing = new ArrayList<>();
        for (int k = 1; k <= shard(first).count(); k++) {
            if (!byIndex.containsKey(k)) {
                missing.add(k + "/" + shard(first).count());
            }
        }
        if (!missing.isEmpty()) {
            throw new IllegalArgumentException("shards missing: " + String.join(", ", missing));
        }
        return new ArrayList<>(byIndex.values());
    }
}
