package org.smas.fcl.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.data.xy.XYSeriesCollection;
import org.smas.fcl.Term;
import org.smas.fcl.chart.TermSeries;

/** Renders the terms of one variable as a line chart (headless). */
public final class MembershipChart {
    private final int width;
    private final int height;

    public MembershipChart(int width, int height) {
        this.width = width;
        this.height = height;
    }

    public void write(String title, List<Term> terms, double lo, double hi, Path png) throws IOException {
        double margin = (hi > lo ? hi - lo : 1) * 0.05;
        double from = lo - margin;
        double to = hi + margin;
        XYSeriesCollection data = new XYSeriesCollection();
        for (Term t : terms) {
            data.addSeries(TermSeries.of(t, from, to));
        }
        JFreeChart chart = ChartFactory.createXYLineChart(title, "x", "membership", data, PlotOrientation.VERTICAL,
                true, false, false);
        chart.getXYPlot().getRangeAxis().setRange(0, 1.05);
        ChartUtils.saveChartAsPNG(png.toFile(), chart, width, height);
    }
}
