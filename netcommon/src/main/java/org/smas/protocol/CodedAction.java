package org.smas.protocol;

/** RCS → simulator, short form: {@code CH 7;TAG t;ID id code;} with a {@link ActionOp short action code}. */
public record CodedAction(long tag, int robotId, int code) implements Message {

    @Override
    public int channel() {
        return Channel.RCS;
    }
}
