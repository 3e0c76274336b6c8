package org.smas.ui.panel;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.ui.RectangleAnchor;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.xy.XYSeriesCollection;
import org.smas.fcl.Term;
import org.smas.fcl.chart.TermSeries;

/**
 * A chart of one fuzzy variable: the membership function of every term over the variable's universe, and
 * vertical markers for live values (inputs or the defuzzified output).
 */
final class VariableChart {
    private static final Color MARKER = new Color(0xd81b60);

    private final String variable;
    private final double lo;
    private final double hi;
    private final XYPlot plot;
    private final ChartPanel panel;
    private final List<ValueMarker> markers = new ArrayList<>();
    private final List<Double> shown = new ArrayList<>();

    VariableChart(String block, String variable, boolean output, List<Term> terms, double lo, double hi) {
        this.variable = variable;
        this.lo = lo;
        this.hi = hi > lo ? hi : lo + 1;
        XYSeriesCollection data = new XYSeriesCollection();
        for (Term t : terms) {
            data.addSeries(TermSeries.of(t, lo, hi));
        }
        JFreeChart chart = ChartFactory.createXYLineChart(block + " · " + variable + (output ? " (output)" : ""),
                variable, "μ", data, PlotOrientation.VERTICAL, true, false, false);
        chart.getTitle().setFont(chart.getTitle().getFont().deriveFont(Font.BOLD, 12f));
        plot = chart.getXYPlot();
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(new Color(0xdddddd));
        plot.setRangeGridlinePaint(new Color(0xdddddd));
        plot.getRangeAxis().setRange(0, 1.08);
        plot.getDomainAxis().setRange(lo, hi > lo ? hi : lo + 1);
        for (int i = 0; i < data.getSeriesCount(); i++) {
            plot.getRenderer().setSeriesStroke(i, new BasicStroke(2f));
        }
        panel = new ChartPanel(chart, false, false, false, false, false);
        panel.setPreferredSize(new Dimension(200, 200));
        panel.setMinimumDrawWidth(120);
        panel.setMinimumDrawHeight(90);
        panel.setMaximumDrawWidth(4000);
        panel.setMaximumDrawHeight(3000);
        panel.setMouseZoomable(false);
    }

    ChartPanel panel() {
        return panel;
    }

    String variable() {
        return variable;
    }

    /** Replaces the markers: one per value, each labelled. Values that are not finite are left out. */
    void mark(List<Double> values, List<String> labels) {
        List<Double> finite = new ArrayList<>();
        List<String> text = new ArrayList<>();
        for (int i = 0; i < values.size(); i++) {
            if (Double.isFinite(values.get(i))) {
                finite.add(values.get(i));
                text.add(labels.get(i));
            }
        }
        if (finite.equals(shown)) {
            return;
        }
        for (ValueMarker m : markers) {
            plot.removeDomainMarker(m);
        }
        markers.clear();
        for (int i = 0; i < finite.size(); i++) {
            ValueMarker m = new ValueMarker(finite.get(i), MARKER, new BasicStroke(2f));
            m.setLabel(text.get(i));
            m.setLabelFont(new Font(Font.SANS_SERIF, Font.BOLD, 11));
            m.setLabelPaint(MARKER);
            // labels beside the line, on the side with room, alternating top and bottom when there are several
            boolean right = finite.get(i) < lo + 0.7 * (hi - lo);
            boolean top = i % 2 == 0;
            m.setLabelAnchor(top ? (right ? RectangleAnchor.TOP_RIGHT : RectangleAnchor.TOP_LEFT)
                    : (right ? RectangleAnchor.BOTTOM_RIGHT : RectangleAnchor.BOTTOM_LEFT));
            m.setLabelTextAnchor(top ? (right ? TextAnchor.TOP_LEFT : TextAnchor.TOP_RIGHT)
                    : (right ? TextAnchor.BOTTOM_LEFT : TextAnchor.BOTTOM_RIGHT));
            plot.addDomainMarker(m);
            markers.add(m);
        }
        shown.clear();
        shown.addAll(finite);
    }

    /** The marked values (for tests). */
    List<Double> marked() {
        return List.copyOf(shown);
    }

    static String num(double v) {
        return String.format(Locale.ROOT, "%.2f", v);
    }
}
