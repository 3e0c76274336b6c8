package org.smas.ui.panel;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.IntConsumer;
import javax.swing.BorderFactory;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import org.smas.fcl.CompiledBlock;
import org.smas.fcl.InputVariable;
import org.smas.fcl.OutputVariable;
import org.smas.geom.Angles;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.sim.WorldSnapshot;

/**
 * The fuzzy systems (both rule files): the membership functions of every variable, with the live inputs and
 * outputs of a selected robot marked, as {@link FuzzyProbe} computes them from the frame. Swing thread only.
 */
final class FuzzyView extends JPanel {
    private final FuzzyProbe probe;
    private final JComboBox<Integer> robot = new JComboBox<>();
    private final JLabel avoidanceText = new JLabel(" ");
    private final JLabel passText = new JLabel(" ");
    private final Map<String, VariableChart> charts = new LinkedHashMap<>();
    private FuzzyProbe.Reading last;

    FuzzyView(FuzzyProbe probe, Side side, IntConsumer onSelect) {
        super(new BorderLayout(4, 4));
        this.probe = probe;
        int first = ObjectIds.firstId(side);
        for (int id = first; id < first + ObjectIds.TEAM_SIZE; id++) {
            robot.addItem(id);
        }
        robot.setName("fuzzyRobot");
        // the chosen robot is ringed on the field from then on
        robot.addActionListener(e -> onSelect.accept(selectedRobot()));
        JPanel top = new JPanel(new FlowLayout(FlowLayout.LEFT));
        top.add(new JLabel("Robot:"));
        top.add(robot);
        top.add(new JLabel("  inputs and outputs computed by the panel from the vision frame, with the robots' "
                + "own input definitions (avoidance: heading for the ball; pass angle: a pass from the ball to this robot)"));
        add(top, BorderLayout.NORTH);

        JPanel blocks = new JPanel(new GridLayout(2, 1, 4, 4));
        blocks.add(blockPanel(probe.avoidanceBlock(), "avoid", avoidanceText));
        blocks.add(blockPanel(probe.passBlock(), "pass", passText));
        blocks.setPreferredSize(new java.awt.Dimension(760, 520));
        add(blocks, BorderLayout.CENTER);
    }

    private JPanel blockPanel(CompiledBlock b, String key, JLabel text) {
        JPanel p = new JPanel(new BorderLayout());
        p.setBorder(BorderFactory.createTitledBorder(b.name() + " — " + b.fileName()));
        JPanel grid = new JPanel(new GridLayout(1, 0, 4, 4));
        for (InputVariable v : b.inputs()) {
            VariableChart c = new VariableChart(b.name(), v.name(), false, v.terms(), v.universeMin(), v.universeMax());
            charts.put(key + "." + v.name(), c);
            grid.add(c.panel());
        }
        for (OutputVariable v : b.outputs()) {
            VariableChart c = new VariableChart(b.name(), v.name(), true, v.terms(), v.universeMin(), v.universeMax());
            charts.put(key + "." + v.name(), c);
            grid.add(c.panel());
        }
        p.add(grid, BorderLayout.CENTER);
        p.add(text, BorderLayout.SOUTH);
        return p;
    }

    int selectedRobot() {
        Integer id = (Integer) robot.getSelectedItem();
        return id == null ? 0 : id;
    }

    JComboBox<Integer> robotSelector() {
        return robot;
    }

    /** Charts by "avoid.VAR" / "pass.VAR". */
    Map<String, VariableChart> charts() {
        return charts;
    }

    FuzzyProbe.Reading lastReading() {
        return last;
    }

    /** Recomputes the selected robot's reading from the snapshot and moves the markers. */
    void update(WorldSnapshot s) {
        if (s == null) {
            return;
        }
        FuzzyProbe.Reading r = probe.read(s, selectedRobot());
        last = r;
        if (r == null) {
            avoidanceText.setText("robot " + selectedRobot() + " is not on the field");
            return;
        }
        FuzzyProbe.Avoidance a = r.avoidance();
        mark("avoid.distance", a.distance(), "d " + VariableChart.num(a.distance()));
        mark("avoid.angle", a.angle(), "a " + VariableChart.num(a.angle()));
        mark("avoid.turn", a.turn(), "turn " + VariableChart.num(a.turn()));
        mark("avoid.speed", a.speed(), "speed " + VariableChart.num(a.speed()));
        if (a.obstacleId() == 0) {
            avoidanceText.setText("robot " + r.robotId() + " → ball: nothing in the way, heads straight (no fuzzy step)");
        } else if (a.fleeing()) {
            avoidanceText.setText("robot " + r.robotId() + " touches robot " + a.obstacleId()
                    + ": flees at top speed (no fuzzy step)");
        } else {
            avoidanceText.setText(String.format(Locale.ROOT,
                    "robot %d → ball: obstacle %d at %.2f R, %.1f° → turn %.1f°, speed %.2f", r.robotId(),
                    a.obstacleId(), a.distance(), a.angle(), a.turn(), a.speed()));
        }
        List<Double> d = new ArrayList<>();
        List<Double> an = new ArrayList<>();
        List<Double> t = new ArrayList<>();
        List<String> dl = new ArrayList<>();
        List<String> al = new ArrayList<>();
        List<String> tl = new ArrayList<>();
        StringBuilder sb = new StringBuilder("pass ball → robot " + r.robotId() + ": ");
        for (FuzzyProbe.PassInput in : r.pass()) {
            d.add(in.distance());
            an.add(in.angle());
            t.add(in.turn());
            dl.add("#" + in.opponentId());
            al.add("#" + in.opponentId());
            tl.add("#" + in.opponentId());
            sb.append(String.format(Locale.ROOT, "#%d %.1f R %.0f° → %.1f°; ", in.opponentId(), in.distance(),
                    in.angle(), in.turn()));
        }
        if (r.pass().isEmpty()) {
            sb.append("no opponent nearer the ball; ");
        }
        sb.append(String.format(Locale.ROOT, "correction %.1f°", Angles.degrees(r.passCorrection())));
        passText.setText(sb.toString());
        markAll("pass.distance", d, dl);
        markAll("pass.angle", an, al);
        markAll("pass.turn", t, tl);
    }

    private void mark(String key, double v, String label) {
        markAll(key, List.of(v), List.of(label));
    }

    private void markAll(String key, List<Double> values, List<String> labels) {
        VariableChart c = charts.get(key);
        if (c != null) {
            c.mark(values, labels);
        }
    }
}
