package org.smas.match.experiments;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;

/** The machine, JDK and commit an experiment ran on, for the top of RESULTS.md. */
record MachineInfo(int cores, String cpu, String memory, String os, String jdk, String commit, String load) {

    /** The same machine and commit, with the load average of now (the end of a run). */
    public MachineInfo withLoadNow() {
        return new MachineInfo(cores, cpu, memory, os, jdk, commit, loadAverage().orElse("unknown"));
    }

    public static MachineInfo probe(Path root) {
        return new MachineInfo(Runtime.getRuntime().availableProcessors(),
                cpuModel().orElse(System.getProperty("os.arch")),
                memTotal().orElse(Runtime.getRuntime().maxMemory() / (1 << 20) + " MiB (JVM max)"),
                System.getProperty("os.name") + " " + System.getProperty("os.version"),
                System.getProperty("java.vm.name") + " " + System.getProperty("java.version") + " ("
                        + System.getProperty("java.vendor") + ")",
                commit(root), loadAverage().orElse("unknown"));
    }

    /** The 1-, 5- and 15-minute load averages: other work on the machine skews every timing figure. */
    static Optional<String> loadAverage() {
        try {
            String[] f = Files.readString(Path.of("/proc/loadavg")).trim().split("\\s+");
            return Optional.of(f[0] + " / " + f[1] + " / " + f[2]);
        } catch (IOException | ArrayIndexOutOfBoundsException e) {
            return Optional.empty();
        }
    }

    static Optional<String> cpuModel() {
        return procField(Path.of("/proc/cpuinfo"), "model name");
    }

    static Optional<String> memTotal() {
        return procField(Path.of("/proc/meminfo"), "MemTotal").map(v -> {
            String[] f = v.trim().split("\\s+");
            try {
                return String.format(java.util.Locale.ROOT, "%.1f GiB", Long.parseLong(f[0]) / 1024.0 / 1024.0);
            } catch (NumberFormatException e) {
                return v;
            }
        });
    }

    /** The value after the first {@code key :} line of a /proc file. */
    static Optional<String> procField(Path file, String key) {
        try {
            for (String line : Files.readAllLines(file)) {
                int colon = line.indexOf(':');
                if (colon > 0 && line.substring(0, colon).trim().equals(key)) {
                    return Optional.of(line.substring(colon + 1).trim());
                }
            }
        } catch (IOException e) {
            // not Linux
        }
        return Optional.empty();
    }

    static String commit(Path root) {
        try {
            Process p = new ProcessBuilder(List.of("git", "rev-parse", "HEAD")).directory(root.toFile())
                    .redirectErrorStream(true).start();
            String out = new String(p.getInputStream().readAllBytes()).trim();
            if (p.waitFor(10, TimeUnit.SECONDS) && p.exitValue() == 0) {
                Process d = new ProcessBuilder(List.of("git", "status", "--porcelain", "--untracked-files=no"))
                        .directory(root.toFile()).redirectErrorStream(true).start();
                String dirty = new String(d.getInputStream().readAllBytes()).trim();
                d.waitFor(10, TimeUnit.SECONDS);
                return out + (dirty.isEmpty() ? "" : " (with uncommitted changes)");
            }
        } catch (IOException e) {
            // no git
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        return "unknown";
    }
}
