package org.smas.fcl.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** {@code smas fcl}: check, evaluate, explain and chart FCL rule files. */
@Command(name = "smas fcl", mixinStandardHelpOptions = true, version = "smas fcl 0.1.0",
        description = "Check, evaluate, explain and chart IEC 61131-7 FCL rule files.",
        subcommands = {CheckCommand.class, EvalCommand.class, ExplainCommand.class, ChartCommand.class,
                CommandLine.HelpCommand.class})
public final class FclCli implements Runnable {

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        System.exit(run(args));
    }

    /** Runs the command line and returns its exit code (0 ok, 1 failure, 2 bad arguments). */
    public static int run(String... args) {
        return commandLine().execute(args);
    }

    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new FclCli());
        cl.setCaseInsensitiveEnumValuesAllowed(true);
        cl.setExecutionExceptionHandler((ex, cmd, parsed) -> {
            cmd.getErr().println("error: " + ex.getMessage());
            cmd.getErr().flush();
            return 1;
        });
        return cl;
    }

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "missing subcommand (check, eval, explain, chart)");
    }
}
