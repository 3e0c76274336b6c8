package org.smas.fcl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.smas.fcl.FclException;
import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzySystem;
import org.smas.fcl.InputVariable;
import org.smas.fcl.OutputVariable;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** Writes one PNG per variable with its membership functions. */
@Command(name = "chart", mixinStandardHelpOptions = true,
        description = "Write a PNG of each variable's membership functions (BLOCK_VARIABLE.png) into DIR.")
final class ChartCommand implements Callable<Integer> {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Parameters(index = "0", paramLabel = "FILE", description = "the FCL file")
    Path file;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "output directory (created)")
    Path out;

    @Option(names = "--block", paramLabel = "NAME", description = "only this function block")
    String block;

    @Option(names = "--width", description = "image width in pixels (default ${DEFAULT-VALUE})")
    int width = 800;

    @Option(names = "--height", description = "image height in pixels (default ${DEFAULT-VALUE})")
    int height = 450;

    @Override
    public Integer call() throws IOException {
        CommandLine cmd = spec.commandLine();
        if (width < 50 || height < 50 || width > 10000 || height > 10000) {
            throw new CommandLine.ParameterException(cmd, "image size must be between 50 and 10000 pixels");
        }
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new CommandLine.ParameterException(cmd, "--out is not a directory: " + out);
        }
        FuzzySystem system;
        try {
            system = LoadedBlock.system(cmd, file);
        } catch (FclException e) {
            cmd.getErr().println("error: " + e.getMessage());
            cmd.getErr().flush();
            return 1;
        }
        java.util.List<CompiledBlock> blocks = block == null ? system.blocks()
                : java.util.List.of(LoadedBlock.block(cmd, system, block));
        Files.createDirectories(out);
        PrintWriter pw = cmd.getOut();
        MembershipChart chart = new MembershipChart(width, height);
        for (CompiledBlock b : blocks) {
            for (InputVariable v : b.inputs()) {
                Path png = out.resolve(b.name() + "_" + v.name() + ".png");
                chart.write(b.name() + " / input " + v.name(), v.terms(), v.universeMin(), v.universeMax(), png);
                pw.println(png);
            }
            for (OutputVariable v : b.outputs()) {
                Path png = out.resolve(b.name() + "_" + v.name() + ".png");
                chart.write(b.name() + " / output " + v.name(), v.terms(), v.universeMin(), v.universeMax(), png);
                pw.println(png);
            }
        }
        pw.flush();
        return 0;
    }
}
