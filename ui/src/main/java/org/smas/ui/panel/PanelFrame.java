package org.smas.ui.panel;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.util.List;
import java.util.Locale;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JDialog;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTabbedPane;
import javax.swing.JTable;
import javax.swing.KeyStroke;
import javax.swing.Timer;
import org.smas.coach.Coach;
import org.smas.coach.permits.PermitView;
import org.smas.protocol.GameState;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.sim.MatchEngine;
import org.smas.sim.WorldSnapshot;
import org.smas.report.ReportJson;
import org.smas.sim.stats.SimReports;

/**
 * The control panel window: the field, the commands, the team slots with their traffic, the fuzzy systems and,
 * at the end, the summary. A Swing timer reads the engine's latest snapshot about 30 times a second; the
 * match runs on its own thread, the coach starts on a worker thread: nothing here waits for a socket.
 */
final class PanelFrame extends JFrame {
    static final int FRAME_MS = 30;
    /** Slower refreshes, in frames of the timer: table and counters, fuzzy charts. */
    private static final int TABLE_EVERY = 4;
    private static final int FUZZY_EVERY = 6;
    static final String KEYS = "Keys: C Coach · S Start · P Pause/Resume · E End · T Trails (Alt+letter on the buttons)";

    private final PanelSetup setup;
    private final MatchEngine engine;
    private final CoachLauncher coach = new CoachLauncher();
    private final MatchControls controls;
    private final FieldView field = new FieldView();
    private final SlotTableModel slots;
    private final JTable slotTable;
    private final TrafficPanel traffic = new TrafficPanel();
    private final FuzzyView fuzzy;
    private final JTabbedPane tabs = new JTabbedPane();
    private final JLabel score = new JLabel();
    private final JLabel clock = new JLabel();
    private final JLabel state = new JLabel();
    private final JLabel hint = new JLabel(" ");
    private final JLabel connected = new JLabel();
    private final JLabel steps = new JLabel();
    private final JLabel teamKey = new JLabel();
    private final JButton coachButton;
    private final JButton startButton;
    private final JButton pauseButton;
    private final JButton endButton;
    private final Timer timer;
    private final javax.swing.JSplitPane split;
    private final Runnable onClosed;
    private JDialog summaryDialog;
    private String summaryText;
    private long frames;

    PanelFrame(PanelSetup setup, Runnable onClosed) {
        super(String.format(Locale.ROOT, "SMAS — simulator control panel (%s vs %s, %s min, seed %d)",
                setup.engine().settings().setup().west().label(), setup.engine().settings().setup().east().label(),
                VariableChart.num(setup.engine().settings().setup().minutes()).replaceAll("\\.?0+$", ""),
                setup.engine().settings().setup().seed()));
        this.setup = setup;
        this.engine = setup.engine();
        this.onClosed = onClosed;
        this.controls = new MatchControls(new MatchControls.Commands() {
            @Override
            public void startCoach() {
                coach.start(setup::coachConfig, st -> refreshControls());
            }

            @Override
            public void start() {
                engine.start();
                refreshControls();
            }

            @Override
            public void pauseOrResume() {
                if (!engine.pause()) {
                    engine.resume();
                }
                refreshControls();
            }

            @Override
            public void end() {
                confirmEnd();
            }
        });
        this.slots = new SlotTableModel(setup.coachedSide());
        this.slotTable = new JTable(slots);
        FuzzyRules rules = engine.settings().fclDir() == null ? FuzzyRules.bundled()
                : FuzzyRules.fromDirectory(engine.settings().fclDir());
        this.fuzzy = new FuzzyView(new FuzzyProbe(rules), setup.coachedSide(), field::setHighlighted);
        coachButton = button(controls.coach, "coachButton");
        startButton = button(controls.start, "startButton");
        pauseButton = button(controls.pause, "pauseButton");
        endButton = button(controls.end, "endButton");

        setJMenuBar(menus());
        JPanel content = new JPanel(new BorderLayout(6, 6));
        content.setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        content.add(toolbar(), BorderLayout.NORTH);
        tabs.addTab("Match", field);
        tabs.addTab("Fuzzy systems", fuzzy);
        tabs.setMnemonicAt(0, KeyEvent.VK_M);
        tabs.setMnemonicAt(1, KeyEvent.VK_F);
        JPanel side = sidePanel();
        side.setMinimumSize(new Dimension(520, 200));
        tabs.setMinimumSize(new Dimension(300, 200));
        split = new javax.swing.JSplitPane(javax.swing.JSplitPane.HORIZONTAL_SPLIT, true, tabs,
                side);
        split.setResizeWeight(1.0); // the field takes what the window gains
        split.setBorder(null);
        content.add(split, BorderLayout.CENTER);
        content.add(statusLine(), BorderLayout.SOUTH);
        setContentPane(content);
        setDefaultCloseOperation(JFrame.DISPOSE_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                shutDown();
            }
        });
        timer = new Timer(FRAME_MS, e -> pump());
        timer.setCoalesce(true);
        pump();
        pack();
        setSize(Math.max(getWidth(), 1500), Math.max(getHeight(), 860));
        java.awt.Rectangle screen = java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds();
        setSize(Math.min(getWidth(), screen.width), Math.min(getHeight(), screen.height));
        setMinimumSize(new Dimension(900, 560));
        validate();
        split.setDividerLocation(Math.max(300, split.getWidth() - side.getPreferredSize().width - split.getDividerSize()));
        setLocationByPlatform(true);
        timer.start();
    }

    private static JButton button(Action a, String name) {
        JButton b = new JButton(a);
        b.setName(name);
        b.setFont(b.getFont().deriveFont(Font.BOLD, 14f));
        b.setFocusable(false); // keys go to the window's shortcuts
        return b;
    }

    private JMenuBar menus() {
        JMenuBar bar = new JMenuBar();
        JMenu match = new JMenu("Match");
        match.setMnemonic(KeyEvent.VK_A);
        for (Action a : new Action[] {controls.coach, controls.start, controls.pause, controls.end}) {
            match.add(new JMenuItem(a));
        }
        JMenu view = new JMenu("View");
        view.setMnemonic(KeyEvent.VK_V);
        JCheckBoxMenuItem trails = new JCheckBoxMenuItem("Trails", field.showsTrails());
        trails.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_T, 0));
        trails.addActionListener(e -> field.setShowTrails(trails.isSelected()));
        view.add(trails);
        JMenu help = new JMenu("Help");
        help.setMnemonic(KeyEvent.VK_H);
        JMenuItem keys = new JMenuItem("Keyboard shortcuts");
        keys.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_F1, 0));
        keys.addActionListener(e -> JOptionPane.showMessageDialog(this, KEYS.replace(" · ", "\n") + "\n\n"
                + "1) press Coach  2) start five RCS processes (smas rcs --coach HOST:PORT)  3) press Start",
                "Keyboard shortcuts", JOptionPane.INFORMATION_MESSAGE));
        help.add(keys);
        bar.add(match);
        bar.add(view);
        bar.add(help);
        return bar;
    }

    private JPanel toolbar() {
        JPanel p = new JPanel();
        p.setLayout(new BoxLayout(p, BoxLayout.X_AXIS));
        p.add(coachButton);
        p.add(Box.createHorizontalStrut(6));
        p.add(startButton);
        p.add(Box.createHorizontalStrut(6));
        p.add(pauseButton);
        p.add(Box.createHorizontalStrut(6));
        p.add(endButton);
        p.add(Box.createHorizontalStrut(12));
        hint.setName("startHint");
        hint.setForeground(new Color(0xb71c1c));
        p.add(hint);
        p.add(Box.createHorizontalGlue());
        score.setName("score");
        score.setFont(score.getFont().deriveFont(Font.BOLD, 22f));
        clock.setName("clock");
        clock.setFont(new Font(Font.MONOSPACED, Font.BOLD, 20));
        state.setName("state");
        state.setFont(state.getFont().deriveFont(Font.BOLD, 14f));
        p.add(score);
        p.add(Box.createHorizontalStrut(18));
        p.add(clock);
        p.add(Box.createHorizontalStrut(12));
        p.add(state);
        return p;
    }

    private JPanel sidePanel() {
        JPanel p = new JPanel(new BorderLayout(4, 4));
        JPanel head = new JPanel(new BorderLayout());
        head.add(new JLabel("Team slots (" + setup.coachedSide().name().toLowerCase(Locale.ROOT) + ")"), BorderLayout.WEST);
        connected.setName("connectedCount");
        head.add(connected, BorderLayout.EAST);
        p.add(head, BorderLayout.NORTH);
        slotTable.setName("slots");
        slotTable.setFillsViewportHeight(true);
        slotTable.setRowHeight(22);
        int[] widths = {44, 80, 118, 76, 64, 66, 56, 82};
        for (int i = 0; i < widths.length; i++) {
            slotTable.getColumnModel().getColumn(i).setPreferredWidth(widths[i]);
        }
        DropColumns.install(slotTable, slots);
        JScrollPane scroll = new JScrollPane(slotTable);
        scroll.setPreferredSize(new Dimension(600, 22 * 5 + 30));
        p.add(scroll, BorderLayout.CENTER);
        p.add(traffic, BorderLayout.SOUTH);
        JPanel wrap = new JPanel(new BorderLayout(4, 4));
        wrap.add(p, BorderLayout.NORTH);
        steps.setName("steps");
        steps.setVerticalAlignment(JLabel.TOP);
        steps.setBorder(BorderFactory.createTitledBorder("Set-up"));
        wrap.add(steps, BorderLayout.CENTER);
        return wrap;
    }

    private JPanel statusLine() {
        JPanel p = new JPanel(new java.awt.GridLayout(0, 1));
        String ports = String.format(Locale.ROOT, "vision %s · actions %s · coach port %s · log %s", setup.vision(),
                setup.actions(), setup.coachPort() == 0 ? "any" : setup.coachPort(),
                setup.log() == null ? "none" : setup.log());
        p.add(new JLabel(ports));
        teamKey.setName("teamKey");
        teamKey.setText(setup.keyFile() == null ? "unauthenticated (no team secret)"
                : "team key " + setup.keyFile() + " (mode 600): smas rcs --secret-file " + setup.keyFile());
        teamKey.setToolTipText(setup.keyFile() == null ? "Actions and frames are not signed: lab use only"
                : "The simulator, the Coach button's coach and every robot need this team secret");
        p.add(teamKey);
        return p;
    }

    // ---- the timer: read, show ----

    private void pump() {
        WorldSnapshot s = engine.snapshot();
        field.show(s);
        String sc = "West " + s.score().west() + " : " + s.score().east() + " East";
        if (!sc.equals(score.getText())) {
            score.setText(sc);
        }
        String cl = MatchClock.of(s.simulatedSeconds(), s.time().totalTicks() * s.time().tickMs() / 1000.0);
        if (!cl.equals(clock.getText())) {
            clock.setText(cl);
        }
        String st = s.time().state().name().toLowerCase(Locale.ROOT);
        if (!st.equals(state.getText())) {
            state.setText(st);
        }
        if (frames++ % TABLE_EVERY == 0) {
            Coach c = coach.coach();
            List<PermitView> permits = c == null ? List.of() : c.permits();
            slots.update(permits, s, engine.intake());
            connected.setText(slots.connected() + " of " + slots.getRowCount() + " connected");
            traffic.update(engine, s, setup.actionTraffic() == null ? null : setup.actionTraffic().get(),
                    c == null ? null : c.stats());
            refreshControls();
        }
        if (frames % FUZZY_EVERY == 0 && tabs.getSelectedComponent() == fuzzy) {
            fuzzy.update(s);
        }
        if (s.time().state() == GameState.ENDED && engine.isEnded() && summaryText == null) {
            showSummary();
        }
    }

    private void refreshControls() {
        Coach c = coach.coach();
        int held = c == null ? 0 : c.permitsHeld();
        int subscribed = slots.subscribed();
        String why = controls.refresh(engine.state(), coach.state(), coach.failure(), held, subscribed,
                setup.robotsNeeded());
        String ready = c == null && setup.robotsNeeded() > 0
                ? "Ready: " + subscribed + " robots on vision, coached from another process — press Start (S)"
                : "Ready: press Start (S)";
        String st = SetupSteps.html(engine.state(), setup.robotsNeeded(), setup.coachHostForRobots() + ":"
                + (c != null ? Integer.toString(c.port()) : setup.coachPort() == 0 ? "PORT" : Integer.toString(setup.coachPort())),
                setup.rcsSecretOption(), c != null, slots.connected(), subscribed) + "<font color='#555555'>" + KEYS + "</font></html>";
        if (!st.equals(steps.getText())) {
            steps.setText(st);
        }
        String h = switch (engine.state()) {
            case WAITING -> why == null ? ready : why;
            case ENDED -> "The match is over";
            default -> " ";
        };
        if (!h.equals(hint.getText())) {
            hint.setText(h);
            boolean blocked = why != null && engine.state() == GameState.WAITING;
            hint.setForeground(blocked ? new Color(0xb71c1c) : new Color(0x1b5e20));
        }
    }

    private void confirmEnd() {
        int answer = JOptionPane.showOptionDialog(this, "End the match now? The log and summary are completed.",
                "End match", JOptionPane.YES_NO_OPTION, JOptionPane.QUESTION_MESSAGE, null,
                new Object[] {"End match", "Keep playing"}, "Keep playing");
        if (answer == 0) {
            engine.end();
            refreshControls();
        }
    }

    private void showSummary() {
        summaryText = SummaryText.of(ReportJson.asMap(SimReports.of(engine)), setup.log());
        summaryDialog = SummaryText.dialog(this, summaryText);
        summaryDialog.setVisible(true);
        refreshControls();
    }

    private void shutDown() {
        timer.stop();
        if (summaryDialog != null) {
            summaryDialog.dispose();
        }
        Thread closer = new Thread(() -> {
            try {
                engine.end();
                coach.close();
            } finally {
                onClosed.run();
            }
        }, "smas-panel-close");
        closer.start();
    }

    // ---- for tests and screenshots (Swing thread) ----

    JButton coachButton() {
        return coachButton;
    }

    JButton startButton() {
        return startButton;
    }

    JButton pauseButton() {
        return pauseButton;
    }

    JButton endButton() {
        return endButton;
    }

    SlotTableModel slots() {
        return slots;
    }

    FieldView field() {
        return field;
    }

    FuzzyView fuzzy() {
        return fuzzy;
    }

    JTabbedPane tabs() {
        return tabs;
    }

    TrafficPanel traffic() {
        return traffic;
    }

    String clockText() {
        return clock.getText();
    }

    String scoreText() {
        return score.getText();
    }

    PanelSetup setup() {
        return setup;
    }

    String stepsText() {
        return steps.getText();
    }

    String teamKeyText() {
        return teamKey.getText();
    }

    String hintText() {
        return hint.getText();
    }

    String summaryText() {
        return summaryText;
    }

    CoachLauncher coachLauncher() {
        return coach;
    }
}
