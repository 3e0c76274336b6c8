package org.smas.ui;

import java.awt.AWTError;
import java.awt.GraphicsEnvironment;
import java.awt.HeadlessException;

/** Whether a window can open here: the one check the panel and the replay viewer make before opening. */
public final class Display {
    private Display() {
    }

    /** Why no window can open here, in one line, or {@code null} when one can. */
    public static String problem() {
        if (GraphicsEnvironment.isHeadless()) {
            String display = System.getenv("DISPLAY");
            return display == null || display.isBlank()
                    ? "DISPLAY is not set (no X display; try xvfb-run)"
                    : "Java runs headless (java.awt.headless=true)";
        }
        try {
            GraphicsEnvironment.getLocalGraphicsEnvironment().getDefaultScreenDevice();
            return null;
        } catch (AWTError | HeadlessException | InternalError | UnsatisfiedLinkError e) {
            return "cannot open the display " + System.getenv("DISPLAY") + " (" + e.getMessage() + ")";
        }
    }
}
