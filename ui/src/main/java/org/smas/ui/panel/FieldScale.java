package org.smas.ui.panel;

import org.smas.geom.Field;

/**
 * Field units → pixels for a component of a given size: the whole field with its goals fits, keeps its
 * aspect ratio and sits in the middle; y points up on the field and down on the screen. At 100 % one unit is
 * {@link Field#PIXELS_PER_UNIT} pixels.
 */
record FieldScale(double pixelsPerUnit, double centreX, double centreY) {

    /** Blank pixels kept around the field (and its goals). */
    static final int PADDING = 12;

    /** The largest scale at which the field with its goals fits into {@code width × height} pixels. */
    public static FieldScale fit(int width, int height) {
        double spanX = Field.LENGTH + 2 * Field.GOAL_DEPTH;
        double spanY = Field.WIDTH;
        double s = Math.min((width - 2.0 * PADDING) / spanX, (height - 2.0 * PADDING) / spanY);
        return new FieldScale(Math.max(s, 1e-3), width / 2.0, height / 2.0);
    }

    public double x(double fieldX) {
        return centreX + fieldX * pixelsPerUnit;
    }

    public double y(double fieldY) {
        return centreY - fieldY * pixelsPerUnit;
    }

    public double length(double units) {
        return units * pixelsPerUnit;
    }

    /** Zoom relative to the design's 182.48 pixels per unit, in percent. */
    public double zoomPercent() {
        return 100 * pixelsPerUnit / Field.PIXELS_PER_UNIT;
    }
}
