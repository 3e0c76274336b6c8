package org.smas.rcs.behaviour;

import java.nio.file.Path;
import java.util.Objects;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzySystem;
import org.smas.fcl.RuleFiles;

/**
 * The two fuzzy rule bases the robots use: {@code avoidCollision} (obstacle avoidance) and
 * {@code AngleControl} (pass angle). Immutable and shareable between threads; every {@link PlayerBrain}
 * makes its own evaluators from it.
 */
public final class FuzzyRules {
    /** File name of the obstacle-avoidance rule base. */
    public static final String AVOIDANCE_FILE = "avoidCollision.fcl";
    /** File name of the pass-angle rule base. */
    public static final String PASS_ANGLE_FILE = "ballPassing.fcl";
    static final String AVOIDANCE_BLOCK = "avoidCollision";
    static final String PASS_ANGLE_BLOCK = "AngleControl";

    private final CompiledBlock avoidance;
    private final CompiledBlock passAngle;

    private FuzzyRules(CompiledBlock avoidance, CompiledBlock passAngle) {
        this.avoidance = Objects.requireNonNull(avoidance);
        this.passAngle = Objects.requireNonNull(passAngle);
        requireVariables(avoidance, AVOIDANCE_FILE, new String[] {"distance", "angle"}, new String[] {"turn", "speed"});
        requireVariables(passAngle, PASS_ANGLE_FILE, new String[] {"distance", "angle"}, new String[] {"turn"});
    }

    /** The rule files bundled with the fcl module. */
    public static FuzzyRules bundled() {
        return Bundled.INSTANCE;
    }

    /**
     * Rule files from a directory (a researcher's edited copies); a file missing there comes from the bundled
     * set.
     *
     * @throws IllegalArgumentException when a file cannot be read or compiled, or lacks a needed variable
     */
    public static FuzzyRules fromDirectory(Path dir) {
        Objects.requireNonNull(dir, "dir");
        return new FuzzyRules(load(dir, AVOIDANCE_FILE, AVOIDANCE_BLOCK), load(dir, PASS_ANGLE_FILE, PASS_ANGLE_BLOCK));
    }

    /** Rules from already compiled systems. */
    public static FuzzyRules of(FuzzySystem avoidance, FuzzySystem passAngle) {
        return new FuzzyRules(pick(avoidance, AVOIDANCE_BLOCK), pick(passAngle, PASS_ANGLE_BLOCK));
    }

    public CompiledBlock avoidance() {
        return avoidance;
    }

    public CompiledBlock passAngle() {
        return passAngle;
    }

    private static CompiledBlock load(Path dir, String file, String block) {
        FuzzySystem system;
        try {
            system = RuleFiles.load(dir, file);
        } catch (Exception e) {
            throw new IllegalArgumentException("cannot load " + file + (dir == null ? "" : " from " + dir) + ": "
                    + e.getMessage(), e);
        }
        return pick(system, block);
    }

    /** The named block, or the file's first block when an edited file renamed it. */
    private static CompiledBlock pick(FuzzySystem system, String block) {
        CompiledBlock b;
        try {
            b = system.block(block);
        } catch (RuntimeException e) {
            b = null;
        }
        return b != null ? b : system.firstBlock();
    }

    private static void requireVariables(CompiledBlock b, String file, String[] inputs, String[] outputs) {
        try {
            for (String in : inputs) {
                b.inputIndex(in);
            }
            for (String out : outputs) {
                b.outputIndex(out);
            }
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage(), e);
        }
    }

    /** Lazily loaded bundled rules (loaded once per JVM, shared by every brain). */
    private static final class Bundled {
        static final FuzzyRules INSTANCE = new FuzzyRules(load(null, AVOIDANCE_FILE, AVOIDANCE_BLOCK),
                load(null, PASS_ANGLE_FILE, PASS_ANGLE_BLOCK));
    }
}
