package org.smas.fcl;

import java.nio.file.Path;

/** Where the project's rule files come from: a directory when one is given, else the bundled copies. */
public final class RuleFiles {
    /** Pass angle rules: block {@code AngleControl}, inputs distance and angle, output turn. */
    public static final String BALL_PASSING = "ballPassing.fcl";
    /** Collision avoidance: block {@code avoidCollision}, inputs distance and angle, outputs turn and speed. */
    public static final String AVOID_COLLISION = "avoidCollision.fcl";

    private RuleFiles() {
    }

    /** {@code dirOrNull/fileName} when a directory is given, else the resource {@code fcl/fileName}. */
    public static FuzzySystem load(Path dirOrNull, String fileName) {
        if (dirOrNull != null) {
            return FuzzySystem.load(dirOrNull.resolve(fileName));
        }
        return FuzzySystem.fromResource("fcl/" + fileName);
    }

    public static FuzzySystem bundled(String fileName) {
        return load(null, fileName);
    }
}
