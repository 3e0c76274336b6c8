package EDU.gatech.cc.is.util;

import java.io.IOException;
import java.io.StreamTokenizer;

/** Static unit and angle helpers (TeamBots 2.0e semantics): headings wrap into [0, 2π). */
public final class Units {
    public static final double PI2 = 2 * Math.PI;
    /** The float literal 99999999999999 widened to double: exactly 1.00000000376832E14. */
    public static final double HUGE = 99999999999999f;

    private static final double METRES_PER_INCH = 0.0254;

    private Units() {
    }

    /** Wraps an angle into [0, 2π). */
    public static double ClipRad(double a) {
        while (a >= PI2) {
            a -= PI2;
        }
        while (a < 0) {
            a += PI2;
        }
        return a;
    }

    /** Wraps an angle in degrees into [0, 360). */
    public static double ClipDeg(double a) {
        while (a >= 360) {
            a -= 360;
        }
        while (a < 0) {
            a += 360;
        }
        return a;
    }

    /** The signed shortest turn from {@code from} to {@code to}, in [−π, π]. */
    public static double BestTurnRad(double from, double to) {
        double d = ClipRad(to) - ClipRad(from);
        if (d > Math.PI) {
            d -= PI2;
        } else if (d < -Math.PI) {
            d += PI2;
        }
        return d;
    }

    /** The signed shortest turn in degrees, in [−180, 180]. */
    public static double BestTurnDeg(double from, double to) {
        double d = ClipDeg(to) - ClipDeg(from);
        if (d > 180) {
            d -= 360;
        } else if (d < -180) {
            d += 360;
        }
        return d;
    }

    public static double DegToRad(double d) {
        return d * Math.PI / 180;
    }

    /** Tenths of a degree to radians. */
    public static double Deg10ToRad(double d) {
        return DegToRad(d / 10);
    }

    public static double RadToDeg(double r) {
        return r * 180 / Math.PI;
    }

    public static double RadToDeg10(double r) {
        return RadToDeg(r) * 10;
    }

    public static double InchToMeter(double i) {
        return i * METRES_PER_INCH;
    }

    /** Tenths of an inch to metres. */
    public static double Inch10ToMeter(double i) {
        return InchToMeter(i / 10);
    }

    public static double MeterToInch(double m) {
        return m / METRES_PER_INCH;
    }

    public static double MeterToInch10(double m) {
        return MeterToInch(m) * 10;
    }

    /** Reads the next number of a tokenizer. */
    public static double readDouble(StreamTokenizer in) throws IOException {
        if (in.nextToken() != StreamTokenizer.TT_NUMBER) {
            throw new IOException("number expected at line " + in.lineno());
        }
        return in.nval;
    }
}
