package EDU.gatech.cc.is.communication;

/** A message could not be sent (e.g. an unknown receiver). */
public class CommunicationException extends Exception {
    private static final long serialVersionUID = 1L;

    public CommunicationException() {
    }

    public CommunicationException(String message) {
        super(message);
    }
}
