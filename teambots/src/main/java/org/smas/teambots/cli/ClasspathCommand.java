package org.smas.teambots.cli;

import EDU.gatech.cc.is.util.Vec2;
import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code smas teambots classpath}: where the TeamBots API is, for {@code javac -cp}. */
@Command(name = "classpath", mixinStandardHelpOptions = true,
        description = {"Prints the classpath to compile a team against: the TeamBots API jar (EDU.gatech.cc.is.* "
                + "and Clay) built beside this module, or, when there is none, the jar or class folder the API runs "
                + "from.", "Example: javac -cp \"$(smas teambots classpath)\" -d myteam MyTeam.java"})
final class ClasspathCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException, URISyntaxException {
        spec.commandLine().getOut().println(apiClasspath());
        spec.commandLine().getOut().flush();
        return 0;
    }

    /** The API jar beside the running jar or class folder, else that jar or folder itself. */
    static Path apiClasspath() throws IOException, URISyntaxException {
        Path origin = Path.of(Vec2.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        Path dir = origin.getParent();
        try (DirectoryStream<Path> jars = Files.newDirectoryStream(dir, "teambots-*-api.jar")) {
            for (Path jar : jars) {
                return jar.toAbsolutePath();
            }
        }
        return origin.toAbsolutePath();
    }
}
