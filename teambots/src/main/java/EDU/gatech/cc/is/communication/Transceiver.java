package EDU.gatech.cc.is.communication;

import EDU.gatech.cc.is.util.CircularBufferEnumeration;

/** Messaging between the robots of one team; receiver ids are player numbers. */
public interface Transceiver {
    void broadcast(Message m);

    void unicast(int id, Message m) throws CommunicationException;

    void multicast(int[] ids, Message m) throws CommunicationException;

    /** A new live cursor over this robot's receive buffer. */
    CircularBufferEnumeration getReceiveChannel();

    void setCommunicationMaxRange(double m);

    boolean connected();

    void quit();
}
