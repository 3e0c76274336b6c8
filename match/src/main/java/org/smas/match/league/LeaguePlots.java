package org.smas.match.league;

import java.awt.Color;
import java.awt.Paint;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.annotations.XYTextAnnotation;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.SymbolAxis;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.PaintScale;
import org.jfree.chart.renderer.xy.XYBlockRenderer;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.xy.DefaultXYZDataset;

/** A league's PNG plots, drawn headless with JFreeChart like the tournaments' plots. */
final class LeaguePlots {
    private static final int WIDTH = 800;
    private static final int HEIGHT = 450;

    private LeaguePlots() {
    }

    /** Wins, draws and losses of each team, in table order. */
    static void standings(List<Standings.Row> table, Path png) throws IOException {
        DefaultCategoryDataset data = new DefaultCategoryDataset();
        for (Standings.Row r : table) {
            data.addValue(r.won(), "won", shortName(r.team()));
            data.addValue(r.drawn(), "drawn", shortName(r.team()));
            data.addValue(r.lost(), "lost", shortName(r.team()));
        }
        JFreeChart chart = ChartFactory.createStackedBarChart("Standings (table order)", "team", "matches", data,
                PlotOrientation.VERTICAL, true, false, false);
        CategoryPlot p = chart.getCategoryPlot();
        p.setBackgroundPaint(Color.WHITE);
        p.setRangeGridlinePaint(Color.GRAY);
        ((NumberAxis) p.getRangeAxis()).setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        p.getDomainAxis().setMaximumCategoryLabelLines(3);
        p.getRenderer().setSeriesPaint(0, new Color(0x4C, 0xAF, 0x50));
        p.getRenderer().setSeriesPaint(1, new Color(0xB0, 0xB0, 0xB0));
        p.getRenderer().setSeriesPaint(2, new Color(0xE5, 0x39, 0x35));
        ChartUtils.saveChartAsPNG(png.toFile(), chart, WIDTH, HEIGHT);
    }

    /** The row team's mean goal difference against the column team: blue ahead, red behind. */
    static void headToHead(List<LeagueTeam> teams, List<HeadToHead.Cell> cells, Path png) throws IOException {
        int n = teams.size();
        String[] names = teams.stream().map(LeagueTeam::label).toArray(String[]::new);
        double[][] xyz = new double[3][cells.size()];
        double max = 1;
        XYPlot plot = new XYPlot();
        for (int k = 0; k < cells.size(); k++) {
            HeadToHead.Cell c = cells.get(k);
            int row = indexOf(names, c.team());
            int col = indexOf(names, c.opponent());
            double gd = c.all().meanGoalDiff();
            xyz[0][k] = col;
            xyz[1][k] = n - 1 - row; // first team on top
            xyz[2][k] = Double.isNaN(gd) ? 0 : gd;
            max = Math.max(max, Math.abs(xyz[2][k]));
            plot.addAnnotation(new XYTextAnnotation(Double.isNaN(gd) ? "–" : String.format(Locale.ROOT, "%+.2f", gd),
                    col, n - 1 - row));
        }
        DefaultXYZDataset data = new DefaultXYZDataset();
        data.addSeries("mean goal difference", xyz);
        XYBlockRenderer renderer = new XYBlockRenderer();
        renderer.setPaintScale(new Diverging(max));
        plot.setDataset(data);
        plot.setRenderer(renderer);
        String[] shown = new String[n];
        String[] reversed = new String[n];
        for (int i = 0; i < n; i++) {
            shown[i] = shortName(names[i]);
            reversed[i] = shortName(names[n - 1 - i]);
        }
        SymbolAxis x = new SymbolAxis("opponent", shown);
        SymbolAxis y = new SymbolAxis("team", reversed);
        x.setRange(-0.5, n - 0.5);
        y.setRange(-0.5, n - 0.5);
        plot.setDomainAxis(x);
        plot.setRangeAxis(y);
        plot.setBackgroundPaint(Color.LIGHT_GRAY);
        JFreeChart chart = new JFreeChart("Head to head: mean goal difference (row team − column team)",
                JFreeChart.DEFAULT_TITLE_FONT, plot, false);
        chart.setBackgroundPaint(Color.WHITE);
        ChartUtils.saveChartAsPNG(png.toFile(), chart, WIDTH, HEIGHT);
    }

    /** A TeamBots team by its class's simple name, so the axes stay readable; the others as labelled. */
    static String shortName(String label) {
        return label.startsWith("teambots:") ? label.substring(label.lastIndexOf('.') + 1).replace("teambots:", "")
                : label;
    }

    private static int indexOf(String[] names, String name) {
        for (int i = 0; i < names.length; i++) {
            if (names[i].equals(name)) {
                return i;
            }
        }
        throw new IllegalArgumentException("no team " + name);
    }

    /** Red (−max) through white (0) to blue (+max). */
    private record Diverging(double max) implements PaintScale {
        @Override
        public double getLowerBound() {
            return -max;
        }

        @Override
        public double getUpperBound() {
            return max;
        }

        @Override
        public Paint getPaint(double value) {
            double t = Math.max(-1, Math.min(1, value / max));
            int fade = (int) Math.round(255 * (1 - Math.abs(t)));
            return t >= 0 ? new Color(fade, fade, 255) : new Color(255, fade, fade);
        }
    }
}
