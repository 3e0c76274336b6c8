package org.smas.report;

/** A goal: its tick and the side that scored ({@code west} or {@code east}). */
public record GoalRecord(long tick, String side) {
}
