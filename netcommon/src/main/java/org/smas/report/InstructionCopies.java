package org.smas.report;

/** The coach's instruction copies the simulator took, and those naming a frame it never sent. */
public record InstructionCopies(long accepted, long unknownFrame) {
}
