package org.smas.sim;

import org.smas.auth.TeamSecret;
import org.smas.transport.fault.FaultSpec;

/**
 * How the simulator treats its network links.
 *
 * @param faults        faults injected into vision frames out and robot actions in ({@code --faults})
 * @param faultsSeed    seed of the fault decisions ({@code --faults-seed})
 * @param controlHoldMs a robot's actions are taken only from the source that commanded it last, until that
 *                      source has been silent this long ({@code --control-hold-ms}); without a secret only
 * @param secret        the team secret ({@code --secret}, {@code --secret-file}): only actions signed under a
 *                      robot's current permit are taken; {@code null}: actions are unauthenticated
 * @param eastTeam      the east team's own ports and secret when two coached teams meet, else {@code null}: then
 *                      the first ports and {@code secret} serve the west team only
 */
public record NetworkSettings(FaultSpec faults, long faultsSeed, long controlHoldMs, TeamSecret secret,
                              EastTeam eastTeam) {

    /**
     * The east team's own vision and action ports ({@code --east-vision-port}, {@code --east-action-port}) and its
     * secret ({@code --east-secret}, {@code --east-secret-file}; {@code null} with no secret), docs/SECURITY.md
     * "Two coached teams".
     */
    public record EastTeam(int visionPort, int actionPort, TeamSecret secret) {
    }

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
        if (eastTeam != null && (secret == null) != (eastTeam.secret() == null)) {
            throw new IllegalArgumentException("give both teams a secret (--secret/--secret-file and "
                    + "--east-secret/--east-secret-file) or neither");
        }
    }

    /** Settings without a team secret. */
    public NetworkSettings(FaultSpec faults, long faultsSeed, long controlHoldMs) {
        this(faults, faultsSeed, controlHoldMs, null, null);
    }

    /** Settings with one team secret (or none) and one set of ports. */
    public NetworkSettings(FaultSpec faults, long faultsSeed, long controlHoldMs, TeamSecret secret) {
        this(faults, faultsSeed, controlHoldMs, secret, null);
    }

    /** The same settings with a team secret. */
    public NetworkSettings withSecret(TeamSecret s) {
        return new NetworkSettings(faults, faultsSeed, controlHoldMs, s, eastTeam);
    }

    public static NetworkSettings defaults() {
        return new NetworkSettings(FaultSpec.NONE, 1, DEFAULT_CONTROL_HOLD_MS);
    }
}
