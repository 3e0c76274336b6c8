package org.smas.ui.panel;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Graphics2D;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.RootPaneContainer;

/** Screenshots of the windows for the tests: the window painted into an image, saved as a PNG. */
final class Screenshots {
    private Screenshots() {
    }

    /** The component as it paints now (on the Swing thread). */
    static BufferedImage paint(JComponent c) throws Exception {
        return ControlPanelTest.onEdt(() -> {
            BufferedImage i = new BufferedImage(Math.max(1, c.getWidth()), Math.max(1, c.getHeight()),
                    BufferedImage.TYPE_INT_RGB);
            Graphics2D g = i.createGraphics();
            c.paint(g);
            g.dispose();
            return i;
        });
    }

    static void save(Window w, Path png) throws Exception {
        assertThat(w).as("window for screenshot " + png).isNotNull();
        BufferedImage img = paint(((RootPaneContainer) w).getRootPane());
        Files.createDirectories(png.toAbsolutePath().getParent());
        if (!ImageIO.write(img, "png", png.toFile())) {
            throw new IOException("no PNG writer for " + png);
        }
    }
}
