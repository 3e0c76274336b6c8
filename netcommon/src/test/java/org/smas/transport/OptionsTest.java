package org.smas.transport;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.net.InetAddress;
import java.time.Duration;
import org.junit.jupiter.api.Test;

class OptionsTest {
    @Test
    void tcpDefaultsAndRefusals() {
        TcpOptions d = TcpOptions.defaults();
        assertThat(d.maxLineLength()).isEqualTo(4096);
        assertThat(d.idleTimeout()).isZero();
        assertThat(d.withHeartbeat(Duration.ofSeconds(1), 2).heartbeatChannel()).isEqualTo(2);
        assertThatThrownBy(() -> d.withMaxLineLength(8)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> d.withHeartbeat(Duration.ofSeconds(1), 3)).hasMessageContaining("channel");
        assertThatThrownBy(() -> d.withWaterMarks(10, 5)).hasMessageContaining("water");
        assertThatThrownBy(() -> d.withIdleTimeout(Duration.ofSeconds(-1))).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void udpDefaultsAndRefusals() throws Exception {
        UdpOptions d = UdpOptions.defaults();
        assertThat(d.maxDatagramSize()).isEqualTo(4096);
        assertThat(d.broadcast()).isFalse();
        assertThatThrownBy(() -> d.withMaxDatagramSize(70_000)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> d.withMulticast(InetAddress.getByName("127.0.0.1"), null))
                .hasMessageContaining("multicast");
        assertThat(d.withMulticast(InetAddress.getByName("239.1.2.3"), null).multicastGroup().getHostAddress())
                .isEqualTo("239.1.2.3");
    }
}
