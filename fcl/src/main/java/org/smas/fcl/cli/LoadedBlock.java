package org.smas.fcl.cli;

import java.nio.file.Files;
import java.nio.file.Path;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzySystem;

import picocli.CommandLine;

/** Loads the file named on the command line; a missing file or block is a usage error (exit 2). */
final class LoadedBlock {
    private LoadedBlock() {
    }

    static FuzzySystem system(CommandLine cmd, Path file) {
        if (!Files.isRegularFile(file)) {
            throw new CommandLine.ParameterException(cmd, "no such file: " + file);
        }
        return FuzzySystem.load(file); // FclException: a broken file, exit 1
    }

    static CompiledBlock block(CommandLine cmd, FuzzySystem system, String name) {
        if (name == null) {
            return system.firstBlock();
        }
        return system.findBlock(name).orElseThrow(() -> new CommandLine.ParameterException(cmd,
                "no function block '" + name + "' in " + system.fileName() + " (blocks: "
                        + String.join(", ", system.blocks().stream().map(CompiledBlock::name).toList()) + ")"));
    }
}
