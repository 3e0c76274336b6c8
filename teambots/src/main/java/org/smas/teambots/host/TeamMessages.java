package org.smas.teambots.host;

import EDU.gatech.cc.is.communication.CommunicationException;
import EDU.gatech.cc.is.communication.Message;
import EDU.gatech.cc.is.util.CircularBuffer;
import org.smas.protocol.ObjectIds;

/**
 * Messaging within one side, as in TeamBots 2.0e: a receive ring of 100 per player number; a message is
 * shallow-cloned and delivered at once, so a robot stepping later in the same tick reads it in that tick.
 */
final class TeamMessages {
    static final int RING = 100;

    private final CircularBuffer[] inbox = new CircularBuffer[ObjectIds.TEAM_SIZE];

    TeamMessages() {
        for (int i = 0; i < inbox.length; i++) {
            inbox[i] = new CircularBuffer(RING);
        }
    }

    CircularBuffer inbox(int player) {
        return inbox[player];
    }

    void unicast(int player, Message m) throws CommunicationException {
        if (player < 0 || player >= inbox.length) {
            throw new CommunicationException("no player " + player + " on this team");
        }
        inbox[player].put(m.clone());
    }

    void broadcast(int from, Message m) {
        for (int p = 0; p < inbox.length; p++) {
            if (p != from) {
                inbox[p].put(m.clone());
            }
        }
    }
}
