package org.smas.teambots.host;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import EDU.gatech.cc.is.communication.CommunicationException;
import EDU.gatech.cc.is.communication.StringMessage;
import EDU.gatech.cc.is.util.CircularBufferEnumeration;
import java.util.NoSuchElementException;
import org.junit.jupiter.api.Test;

/** Messaging within a side, as TeamBots 2.0e delivers it. */
class TeamMessagesTest {
    private final TeamMessages messages = new TeamMessages();

    @Test
    void aCursorIsLiveAndEachHasItsOwnPosition() throws CommunicationException {
        CircularBufferEnumeration first = messages.inbox(2).elements();
        messages.unicast(2, new StringMessage("go"));
        CircularBufferEnumeration second = messages.inbox(2).elements();
        assertThat(first.hasMoreElements()).isTrue();
        assertThat(((StringMessage) first.nextElement()).val).isEqualTo("go");
        assertThat(first.hasMoreElements()).isFalse();
        assertThat(((StringMessage) second.nextElement()).val).isEqualTo("go");
        assertThatThrownBy(first::nextElement).isInstanceOf(NoSuchElementException.class);
    }

    @Test
    void messagesAreCopiesAndTheRingKeepsTheLastHundred() throws CommunicationException {
        StringMessage m = new StringMessage("a");
        for (int i = 0; i < TeamMessages.RING + 5; i++) {
            messages.unicast(0, m);
        }
        CircularBufferEnumeration c = messages.inbox(0).elements();
        int n = 0;
        while (c.hasMoreElements()) {
            assertThat(c.nextElement()).isNotSameAs(m);
            n++;
        }
        assertThat(n).isEqualTo(TeamMessages.RING);
    }

    @Test
    void broadcastSkipsTheSenderAndUnknownReceiversThrow() {
        messages.broadcast(1, new StringMessage());
        assertThat(messages.inbox(1).elements().hasMoreElements()).isFalse();
        assertThat(messages.inbox(4).elements().hasMoreElements()).isTrue();
        assertThatThrownBy(() -> messages.unicast(5, new StringMessage())).isInstanceOf(CommunicationException.class);
    }
}
