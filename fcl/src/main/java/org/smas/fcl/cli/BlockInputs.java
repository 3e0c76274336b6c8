package org.smas.fcl.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.smas.fcl.CogMode;
import org.smas.fcl.FclException;
import org.smas.fcl.CompiledBlock;

import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** What {@code eval} and {@code explain} both take: the file, the block, the COG mode and name=value inputs. */
final class BlockInputs {
    @Parameters(index = "0", paramLabel = "FILE", description = "the FCL file")
    Path file;

    @Parameters(index = "1..*", paramLabel = "name=value", description = "input values")
    List<String> assignments = new ArrayList<>();

    @Option(names = "--block", paramLabel = "NAME", description = "function block (default: the first)")
    String block;

    @Option(names = "--mode", paramLabel = "MODE", description = "defuzzification: exact (default; closed form) or jfl (jFuzzyLogic's 1000 samples)")
    CogMode mode = CogMode.EXACT;

    /**
     * The chosen block, or {@code null} after printing the error of a broken rule file (exit 1); a missing
     * file or block is a usage error (exit 2).
     */
    CompiledBlock loadOrReport(CommandLine cmd) {
        try {
            return LoadedBlock.block(cmd, LoadedBlock.system(cmd, file), block);
        } catch (FclException e) {
            cmd.getErr().println("error: " + e.getMessage());
            cmd.getErr().flush();
            return null;
        }
    }
}
