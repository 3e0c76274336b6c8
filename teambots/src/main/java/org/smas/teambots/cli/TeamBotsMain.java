package org.smas.teambots.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** {@code smas teambots}: tools for bringing a TeamBots SoccerBots team. */
@Command(name = "smas teambots", mixinStandardHelpOptions = true,
        description = "TeamBots SoccerBots teams: the API to compile against, and a check that a team loads and plays.",
        subcommands = {ClasspathCommand.class, CheckCommand.class})
public final class TeamBotsMain implements Runnable {

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        System.exit(new CommandLine(new TeamBotsMain()).execute(args));
    }

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "a subcommand is needed: classpath or check");
    }
}
