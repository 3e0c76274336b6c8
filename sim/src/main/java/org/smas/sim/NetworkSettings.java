package org.smas.sim;

import org.smas.transport.fault.FaultSpec;

/**
 * How the simulator treats its network links.
 *
 * @param faults        faults injected into vision frames out and robot actions in ({@code --faults})
 * @param faultsSeed    seed of the fault decisions ({@code --faults-seed})
 * @param controlHoldMs a robot's actions are taken only from the source that commanded it last, until that
 *                      source has been silent this long ({@code --control-hold-ms})
 */
public record NetworkSettings(FaultSpec faults, long faultsSeed, long controlHoldMs) {

    public static final long DEFAULT_CONTROL_HOLD_MS = 500;
    /** A vision subscription not renewed for this long no longer holds its robot (clients renew every 3 s). */
    public static final long SUBSCRIBER_LIVE_MS = 10_000;

    public NetworkSettings {
        if (faults == null) {
            faults = FaultSpec.NONE;
        }
        if (controlHoldMs <= 0) {
            throw new IllegalArgumentException("--control-hold-ms must be positive, got " + controlHoldMs);
        }
    }

    public static NetworkSettings defaults() {
        return new NetworkSettings(FaultSpec.NONE, 1, DEFAULT_CONTROL_HOLD_MS);
    }
}
