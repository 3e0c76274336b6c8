package org.smas.match.experiments;

import com.fasterxml.jackson.databind.JsonNode;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

import java.awt.Color;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/** The PNG plots of RESULTS.md, drawn headless with JFreeChart. */
final class Plots {
    private static final int WIDTH = 800;
    private static final int HEIGHT = 450;

    private Plots() {
    }

    /**
     * Response time per coordination mode as a percentile distribution, HdrHistogram style: x is the percentile
     * on a log axis (50 %, 90 %, 99 %, 99.9 % …), y the response time in ms on a log axis, with the design's best
     * (13 ms) and the real-time limit (40 ms) marked. Needs {@code response_ms.distribution}; without it, the
     * percentiles as bars.
     */
    public static void latency(Map<String, JsonNode> summaryByMode, Path png) throws IOException {
        boolean dist = summaryByMode.values().stream()
                .allMatch(s -> s.path("response_ms").path("distribution").isArray()
                        && !s.path("response_ms").path("distribution").isEmpty());
        JFreeChart chart;
        if (dist) {
            XYSeriesCollection data = new XYSeriesCollection();
            for (Map.Entry<String, JsonNode> e : summaryByMode.entrySet()) {
                XYSeries series = new XYSeries(e.getKey());
                double lastX = 1;
                for (JsonNode point : e.getValue().path("response_ms").path("distribution")) {
                    double p = point.get(0).asDouble();
                    double ms = Math.max(0.001, point.get(1).asDouble());
                    // 1 / (1 − p): 50 % → 2, 90 % → 10, 99 % → 100; the maximum one step beyond the last
                    double x = p >= 100 ? lastX * 2 : 1 / (1 - p / 100);
                    lastX = x;
                    series.add(x, ms);
                }
                data.addSeries(series);
            }
            chart = ChartFactory.createXYLineChart("Response time per cycle, real time (percentile distribution)",
                    "percentile (log axis of 1/(1 − p); the last point is the maximum)", "response time, ms (log axis)", data, PlotOrientation.VERTICAL, true, false, false);
            XYPlot plot = chart.getXYPlot();
            LogAxis x = new LogAxis(plot.getDomainAxis().getLabel());
            x.setBase(10);
            x.setSmallestValue(1);
            x.setAutoTickUnitSelection(false);
            x.setTickUnit(new NumberTickUnit(1));
            x.setNumberFormatOverride(new PercentileFormat());
            plot.setDomainAxis(x);
            LogAxis y = new LogAxis(plot.getRangeAxis().getLabel());
            y.setBase(10);
            y.setSmallestValue(0.01);
            y.setAutoTickUnitSelection(false);
            y.setTickUnit(new NumberTickUnit(1));
            y.setNumberFormatOverride(new java.text.DecimalFormat("0.###"));
            plot.setRangeAxis(y);
            for (double[] mark : new double[][] {{13, 0}, {40, 1}}) {
                ValueMarker m = new ValueMarker(mark[0], mark[1] == 0 ? new Color(0, 120, 0) : Color.RED,
                        new java.awt.BasicStroke(1.5f));
                m.setLabel(mark[1] == 0 ? "design's best, 13 ms" : "real-time limit, 40 ms");
                m.setLabelAnchor(org.jfree.chart.ui.RectangleAnchor.TOP_LEFT);
                m.setLabelTextAnchor(org.jfree.chart.ui.TextAnchor.BOTTOM_LEFT);
                plot.addRangeMarker(m);
            }
        } else {
            DefaultCategoryDataset data = new DefaultCategoryDataset();
            for (Map.Entry<String, JsonNode> e : summaryByMode.entrySet()) {
                JsonNode r = e.getValue().path("response_ms");
                for (String p : List.of("p50", "p90", "p99", "max")) {
                    data.addValue(r.path(p).asDouble(), e.getKey(), p);
                }
            }
            chart = ChartFactory.createBarChart("Response time per cycle (real time, all processes on one machine)",
                    "percentile", "ms", data, PlotOrientation.VERTICAL, true, false, false);
        }
        save(chart, png, WIDTH);
    }

    /** Labels a point x = 1/(1 − p) of the percentile axis with its percentile p. */
    private static final class PercentileFormat extends java.text.NumberFormat {
        @Override
        public StringBuffer format(double x, StringBuffer to, java.text.FieldPosition pos) {
            double p = 100 * (1 - 1 / x);
            return to.append(new java.text.DecimalFormat("0.###").format(p)).append(" %");
        }

        @Override
        public StringBuffer format(long x, StringBuffer to, java.text.FieldPosition pos) {
            return format((double) x, to, pos);
        }

        @Override
        public Number parse(String source, java.text.ParsePosition pos) {
            throw new UnsupportedOperationException();
        }
    }

    private static void save(JFreeChart chart, Path png, int width) throws IOException {
        chart.getPlot().setBackgroundPaint(Color.WHITE);
        if (chart.getPlot() instanceof CategoryPlot p) {
            p.setRangeGridlinePaint(Color.GRAY);
        } else if (chart.getPlot() instanceof XYPlot p) {
            p.setRangeGridlinePaint(Color.GRAY);
            p.setDomainGridlinePaint(Color.GRAY);
        }
        ChartUtils.saveChartAsPNG(png.toFile(), chart, width, HEIGHT);
    }


    public static void passOutcomes(PassTotals t, Path png) throws IOException {
        DefaultCategoryDataset data = new DefaultCategoryDataset();
        data.addValue(t.completed(), "passes", "completed");
        data.addValue(t.completedTeammate(), "passes", "other teammate");
        data.addValue(t.intercepted(), "passes", "intercepted");
        data.addValue(t.lost(), "passes", "lost");
        JFreeChart chart = ChartFactory.createBarChart("Outcomes of " + t.kicked() + " kicked passes",
                "outcome", "passes", data, PlotOrientation.VERTICAL, false, false, false);
        save(chart, png, WIDTH);
    }

    /** Goals per match and seed, for each series (e.g. coached, DMod vs coached, baseline, DMod vs baseline). */
    public static void goals(Map<String, List<? extends JsonNode>> series, Path png) throws IOException {
        DefaultCategoryDataset data = new DefaultCategoryDataset();
        for (Map.Entry<String, List<? extends JsonNode>> e : series.entrySet()) {
            String label = e.getKey();
            boolean east = label.startsWith("DMod");
            for (JsonNode s : e.getValue()) {
                data.addValue(s.path("score").path(east ? "east" : "west").asInt(), label,
                        Long.toString(s.path("seed").asLong()));
            }
        }
        JFreeChart chart = ChartFactory.createBarChart("Goals per match", "seed", "goals", data,
                PlotOrientation.VERTICAL, true, false, false);
        save(chart, png, Math.max(WIDTH, 40 * data.getColumnCount()));
    }
}
