package EDU.gatech.cc.is.communication;

/** A message carrying one string. */
public class StringMessage extends Message {
    private static final long serialVersionUID = 1L;

    public String val = "empty";

    public StringMessage() {
    }

    public StringMessage(String val) {
        this.val = val;
    }
}
