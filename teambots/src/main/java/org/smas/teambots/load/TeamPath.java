package org.smas.teambots.load;

import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.jar.JarFile;
import java.util.zip.ZipEntry;

/**
 * Where a team's classes come from: class folders and jars, searched in order ({@code --team-path A:B:...}).
 * Holds its jars open until closed.
 */
public final class TeamPath implements Closeable {
    private final List<Path> entries;
    private final List<Object> sources = new ArrayList<>();

    private TeamPath(List<Path> entries) throws IOException {
        this.entries = List.copyOf(entries);
        for (Path p : entries) {
            sources.add(Files.isDirectory(p) ? p : new JarFile(p.toFile()));
        }
    }

    /** Parses {@code A:B:...}; every entry must be a folder or a jar. */
    public static TeamPath parse(String spec) {
        if (spec == null || spec.isBlank()) {
            throw new IllegalArgumentException("the team path is empty");
        }
        List<Path> entries = new ArrayList<>();
        for (String part : spec.split(java.io.File.pathSeparator)) {
            if (part.isBlank()) {
                continue;
            }
            Path p = Path.of(part);
            if (!Files.isDirectory(p) && !(Files.isRegularFile(p) && part.endsWith(".jar"))) {
                throw new IllegalArgumentException("team path entry is neither a folder nor a jar: " + part);
            }
            entries.add(p);
        }
        try {
            return new TeamPath(entries);
        } catch (IOException e) {
            throw new IllegalArgumentException("cannot open team path " + spec + ": " + e.getMessage(), e);
        }
    }

    public List<Path> entries() {
        return entries;
    }

    /** The class file of {@code internalName} (e.g. {@code MyTeam}, {@code a/b/C}), or {@code null}. */
    public byte[] classBytes(String internalName) {
        String resource = internalName + ".class";
        try {
            for (Object s : sources) {
                if (s instanceof Path dir) {
                    Path f = dir.resolve(resource);
                    if (Files.isRegularFile(f)) {
                        return Files.readAllBytes(f);
                    }
                } else {
                    JarFile jar = (JarFile) s;
                    ZipEntry e = jar.getEntry(resource);
                    if (e != null) {
                        try (InputStream in = jar.getInputStream(e)) {
                            return in.readAllBytes();
                        }
                    }
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + resource + " from the team path", e);
        }
        return null;
    }

    /** The path as {@code --team-path} takes it: {@code A:B:...}. */
    public String spec() {
        return String.join(java.io.File.pathSeparator, entries.stream().map(Path::toString).toList());
    }

    @Override
    public String toString() {
        return spec();
    }

    @Override
    public void close() throws IOException {
        for (Object s : sources) {
            if (s instanceof JarFile jar) {
                jar.close();
            }
        }
    }
}
