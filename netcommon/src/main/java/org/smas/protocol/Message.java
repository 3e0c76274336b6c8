package org.smas.protocol;

/**
 * One protocol message: {@code CH source;TAG id;content pieces;} (DESIGN.md §2, docs/PROTOCOL.md).
 * Every message knows the channel it comes from and its tag (unique and increasing per sender).
 */
public sealed interface Message
        permits VisionFrame, CoachInstruction, RobotAction, CodedAction, PermitRequest, PermitGrant,
        PermitDecline, VisionSubscription, Heartbeat, GameStateChange, InstructionCopy {

    /** Source channel code, see {@link Channel}. */
    int channel();

    /** Message id, unique and increasing per sender. */
    long tag();
}
