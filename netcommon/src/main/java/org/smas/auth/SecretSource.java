package org.smas.auth;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.SecureRandom;
import java.util.HexFormat;

/**
 * Where a match's team secret comes from: none (unauthenticated, for lab use), a fresh random one for this match
 * (the default of the local launcher and of the control panel), a given text, or a given file. The launcher and
 * the simulator with its panel turn it into one file that only the user can read and hand that file to the
 * simulator, the coach and every RCS. {@link #fromOptions} is the one reading of {@code --secret},
 * {@code --secret-file} and {@code --no-secret} for every command that takes all three.
 */
public record SecretSource(Kind kind, String text, Path file) {
    public enum Kind { NONE, FRESH, TEXT, FILE }

    /** The secret file the launcher writes in the match's log folder. */
    public static final String KEY_FILE = "team.key";
    /** The east team's own fresh secret when two coached teams meet. */
    public static final String EAST_KEY_FILE = "team-east.key";
    /** Random bytes in a fresh secret: 256 bits, as the HMAC key length. */
    private static final int FRESH_BYTES = 32;

    public SecretSource {
        if (kind == null) {
            throw new IllegalArgumentException("secret kind missing");
        }
        if (kind == Kind.TEXT && (text == null || text.strip().length() < 8)) {
            throw new IllegalArgumentException("--secret needs at least 8 characters");
        }
        if (kind == Kind.FILE && (file == null || !Files.isReadable(file))) {
            throw new IllegalArgumentException("--secret-file " + file + " cannot be read");
        }
    }

    /**
     * The source the three options choose, or {@code otherwise} when none is given.
     *
     * @throws IllegalArgumentException for two choices at once or an unusable one
     */
    public static SecretSource fromOptions(String text, Path file, boolean none, SecretSource otherwise) {
        int given = (text != null ? 1 : 0) + (file != null ? 1 : 0) + (none ? 1 : 0);
        if (given > 1) {
            throw new IllegalArgumentException("--secret, --secret-file and --no-secret exclude each other");
        }
        if (text != null) {
            return text(text);
        }
        if (file != null) {
            return file(file);
        }
        return none ? none() : otherwise;
    }

    /** Whether {@link #resolve} writes a key file (a fresh or given text) rather than naming one or none. */
    public boolean writesKeyFile() {
        return kind == Kind.FRESH || kind == Kind.TEXT;
    }

    public static SecretSource none() {
        return new SecretSource(Kind.NONE, null, null);
    }

    public static SecretSource fresh() {
        return new SecretSource(Kind.FRESH, null, null);
    }

    public static SecretSource text(String secret) {
        return new SecretSource(Kind.TEXT, secret, null);
    }

    public static SecretSource file(Path f) {
        return new SecretSource(Kind.FILE, null, f);
    }

    /**
     * The file every process reads the secret from, or null without one. A fresh or given text is written to
     * {@code dir/team.key}, created readable and writable by the user alone.
     */
    public Path resolve(Path dir) throws IOException {
        return resolve(dir, KEY_FILE);
    }

    /**
     * The east team's secret file when two coached teams meet (docs/SECURITY.md, "Two coached teams"): a fresh
     * secret of its own in {@code dir/team-east.key}, so neither team can sign for the other's robots; a given
     * secret (text or file) is shared by both teams and none stays none: then {@code westFile}.
     */
    public Path resolveEast(Path dir, Path westFile) throws IOException {
        return kind == Kind.FRESH ? resolve(dir, EAST_KEY_FILE) : westFile;
    }

    private Path resolve(Path dir, String keyFile) throws IOException {
        switch (kind) {
            case NONE:
                return null;
            case FILE:
                return file.toAbsolutePath();
            default:
                String secret = kind == Kind.TEXT ? text.strip() : freshSecret();
                Path key = dir.resolve(keyFile).toAbsolutePath();
                Files.deleteIfExists(key);
                Files.createFile(key, PosixFilePermissions.asFileAttribute(PosixFilePermissions.fromString("rw-------")));
                Files.writeString(key, secret + "\n", StandardCharsets.US_ASCII);
                return key;
        }
    }

    /**
     * As {@link #resolve}, a written key file going into a fresh folder under the temporary folder that only the
     * user can open ({@code prefix…}); the file and the folder are deleted when this JVM exits (the secret is
     * this run's alone).
     */
    public Path resolveTemporary(String prefix) throws IOException {
        if (!writesKeyFile()) {
            return resolve(null);
        }
        Path dir = Files.createTempDirectory(prefix,
                PosixFilePermissions.asFileAttribute(PosixFilePermissions.fromString("rwx------")));
        dir.toFile().deleteOnExit(); // registered first: deleted after the file
        Path key = resolve(dir);
        key.toFile().deleteOnExit();
        return key;
    }

    private static String freshSecret() {
        byte[] b = new byte[FRESH_BYTES];
        new SecureRandom().nextBytes(b);
        return HexFormat.of().formatHex(b);
    }
}
