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
}
