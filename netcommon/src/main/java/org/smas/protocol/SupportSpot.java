package org.smas.protocol;

/**
 * {@code SP robotId x y} (extension): while the team assists a ball carrier, robot {@code robotId} gets open at
 * field point (x, y) — field coordinates, as in vision frames — so the carrier has a pass to make.
 */
public record SupportSpot(int robotId, double x, double y) {
}
