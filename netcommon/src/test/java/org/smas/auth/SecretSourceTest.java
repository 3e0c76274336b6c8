package org.smas.auth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SecretSourceTest {
    @TempDir
    Path tmp;

    @Test
    void aFreshSecretIsRandomEveryMatchAndOnlyTheUserCanReadIt() throws Exception {
        Path a = SecretSource.fresh().resolve(Files.createDirectory(tmp.resolve("a")));
        Path b = SecretSource.fresh().resolve(Files.createDirectory(tmp.resolve("b")));
        assertThat(a.getFileName().toString()).isEqualTo(SecretSource.KEY_FILE);
        assertThat(Files.getPosixFilePermissions(a)).containsExactlyInAnyOrder(PosixFilePermission.OWNER_READ,
                PosixFilePermission.OWNER_WRITE);
        assertThat(Files.readString(a).strip()).matches("[0-9a-f]{64}").isNotEqualTo(Files.readString(b).strip());
    }

    @Test
    void aGivenSecretIsWrittenAsGivenAndAGivenFileUsedAsItIs() throws Exception {
        assertThat(Files.readString(SecretSource.text(" our team key ").resolve(tmp))).isEqualTo("our team key\n");
        Path own = Files.writeString(tmp.resolve("own.key"), "mine-and-long\n");
        assertThat(SecretSource.file(own).resolve(tmp.resolve("elsewhere"))).isEqualTo(own.toAbsolutePath());
        assertThat(SecretSource.none().resolve(tmp)).isNull();
    }

    @Test
    void aBadSecretFailsBeforeAnythingStarts() {
        assertThatThrownBy(() -> SecretSource.text("short")).hasMessageContaining("at least 8");
        assertThatThrownBy(() -> SecretSource.file(tmp.resolve("missing"))).hasMessageContaining("cannot be read");
    }

    @Test
    void theThreeOptionsAreReadOnceAndNoOptionMeansWhatTheCommandSays() {
        assertThat(SecretSource.fromOptions(null, null, false, SecretSource.fresh()).kind()).isEqualTo(SecretSource.Kind.FRESH);
        assertThat(SecretSource.fromOptions(null, null, false, null)).isNull();
        assertThat(SecretSource.fromOptions(null, null, true, SecretSource.fresh()).kind()).isEqualTo(SecretSource.Kind.NONE);
        assertThat(SecretSource.fromOptions("our team key", null, false, null).kind()).isEqualTo(SecretSource.Kind.TEXT);
        assertThatThrownBy(() -> SecretSource.fromOptions("our team key", tmp, false, null))
                .hasMessageContaining("exclude each other");
    }

    @Test
    void aTemporaryKeyFileIsInAFolderOnlyTheUserCanOpen() throws Exception {
        Path key = SecretSource.fresh().resolveTemporary("smas-test-");
        assertThat(Files.getPosixFilePermissions(key.getParent())).containsExactlyInAnyOrder(
                PosixFilePermission.OWNER_READ, PosixFilePermission.OWNER_WRITE, PosixFilePermission.OWNER_EXECUTE);
        assertThat(Files.getPosixFilePermissions(key)).containsExactlyInAnyOrder(PosixFilePermission.OWNER_READ,
                PosixFilePermission.OWNER_WRITE);
        assertThat(SecretSource.none().resolveTemporary("smas-test-")).isNull();
        Files.delete(key);
        Files.delete(key.getParent());
    }
}
