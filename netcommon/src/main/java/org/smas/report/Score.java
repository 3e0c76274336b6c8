package org.smas.report;

public record Score(int west, int east) {
}
