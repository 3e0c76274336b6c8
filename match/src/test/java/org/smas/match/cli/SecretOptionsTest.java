package org.smas.match.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.smas.match.MatchEngineKind;
import org.smas.auth.SecretSource.Kind;
import picocli.CommandLine;

class SecretOptionsTest {
    private static SecretOptions parse(String... args) {
        SecretOptions o = new SecretOptions();
        new CommandLine(o).parseArgs(args);
        return o;
    }

    @Test
    void theProcessesPlayWithAFreshSecretUnlessToldOtherwise() {
        assertThat(parse().source(MatchEngineKind.PROCESSES).kind()).isEqualTo(Kind.FRESH);
        assertThat(parse("--no-secret").source(MatchEngineKind.PROCESSES).kind()).isEqualTo(Kind.NONE);
        assertThat(parse("--secret", "our team key").source(MatchEngineKind.PROCESSES).kind()).isEqualTo(Kind.TEXT);
        // the in-process engine has no network to guard
        assertThat(parse().source(MatchEngineKind.INPROC).kind()).isEqualTo(Kind.NONE);
    }

    @Test
    void twoChoicesAtOnceAreRefused() {
        assertThatThrownBy(() -> parse("--no-secret", "--secret", "our team key").source(MatchEngineKind.PROCESSES))
                .hasMessageContaining("exclude each other");
    }
}
