package org.smas.protocol;

/**
 * Coach → simulator (extension, docs/PROTOCOL.md 3.10): a copy of an instruction the coach sent its robots,
 * {@code CH 2;TAG t;IC frameTag;[GS s o;]{ID id s o;}{SP id x y;}[AU epoch counter mac;]}, so the simulator can
 * record and show what the coach decided. It never changes the physics.
 *
 * @param instruction the instruction as the robots got it (same TAG), with the frame it answers ({@code IC})
 * @param auth        under a team secret the coach's signature ({@code AU}, docs/SECURITY.md), else {@code null}
 */
public record InstructionCopy(CoachInstruction instruction, ActionAuth auth) implements Message {

    public InstructionCopy {
        if (instruction.frameTag() < 0) {
            throw new IllegalArgumentException("a copy names the frame its instruction answers");
        }
    }

    /** An unsigned copy. */
    public InstructionCopy(CoachInstruction instruction) {
        this(instruction, null);
    }

    /** The same copy carrying {@code a} ({@code null}: none). */
    public InstructionCopy withAuth(ActionAuth a) {
        return new InstructionCopy(instruction, a);
    }

    @Override
    public int channel() {
        return Channel.COACH;
    }

    @Override
    public long tag() {
        return instruction.tag();
    }

    /** The TAG of the vision frame the instruction answers. */
    public long frameTag() {
        return instruction.frameTag();
    }
}
