package org.smas.ui.panel;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.InputMap;
import javax.swing.JButton;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.KeyStroke;
import javax.swing.Timer;
import org.smas.protocol.Side;
import org.smas.sim.play.Goal;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.replay.RecordedMatch;
import org.smas.sim.replay.ReplayPlayer;
import org.smas.sim.replay.ReplaySpeed;

/**
 * The replay window ({@code smas replay LOG --view}): the field as the control panel draws it, the score and
 * the match clock, a transport bar (to the start, 5 s back, a tick back, play/pause, a tick on, 5 s on, to the
 * end, speed), a seek slider over the whole match with the goals marked. It reads a {@link RecordedMatch} and
 * moves a {@link ReplayPlayer}; a Swing timer lets wall time pass while it plays. Swing thread only.
 */
final class ReplayFrame extends JFrame {
    static final int FRAME_MS = 20;
    /** Longest wall time one timer event lets pass (a stalled machine must not jump the replay). */
    private static final double MAX_STEP_SECONDS = 0.1;
    static final String KEYS = "Keys: Space play/pause · ←/→ one tick · Shift+←/→ 5 s · Home/End · +/− speed"
            + " · PgUp/PgDn previous/next goal · T trails · F1 help";

    private final RecordedMatch match;
    private final ReplayPlayer player;
    private final Runnable onClosed;
    private final FieldView field = new FieldView();
    private final SeekSlider slider;
    private final JLabel score = new JLabel();
    private final JLabel clock = new JLabel();
    private final JLabel tickLabel = new JLabel();
    private final JLabel state = new JLabel();
    private final JLabel note = new JLabel();
    private final JComboBox<ReplaySpeed> speeds = new JComboBox<>(ReplaySpeed.values());
    private final Timer timer;
    private final Action playPause;
    private final Action stepBack;
    private final Action stepForward;
    private final Action skipBack;
    private final Action skipForward;
    private final Action toStart;
    private final Action toEnd;
    private final Action faster;
    private final Action slower;
    private final Action previousGoal;
    private final Action nextGoal;
    private final JButton playButton;
    private long shownTick = -1;
    private long lastNanos;
    private boolean updatingControls;

    ReplayFrame(RecordedMatch match, Path file, ReplaySpeed speed, Runnable onClosed) {
        super(title(match, file));
        this.match = match;
        this.player = ReplayPlayer.of(match);
        this.player.setSpeed(speed);
        this.onClosed = onClosed;
        this.slider = new SeekSlider(match.lastTick(), match.goals(), this::describeTick, this::describeGoal);

        playPause = action("Play", KeyStroke.getKeyStroke(KeyEvent.VK_SPACE, 0), "Play or pause", player::togglePlay);
        stepBack = action("◀ Tick", KeyStroke.getKeyStroke(KeyEvent.VK_LEFT, 0), "One tick back (pauses)",
                () -> player.step(-1));
        stepForward = action("Tick ▶", KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT, 0), "One tick on (pauses)",
                () -> player.step(1));
        skipBack = action("◀◀ 5 s", KeyStroke.getKeyStroke(KeyEvent.VK_LEFT, InputEvent.SHIFT_DOWN_MASK),
                "5 seconds back", () -> player.skip(-ReplayPlayer.SKIP_SECONDS));
        skipForward = action("5 s ▶▶", KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT, InputEvent.SHIFT_DOWN_MASK),
                "5 seconds on", () -> player.skip(ReplayPlayer.SKIP_SECONDS));
        toStart = action("|◀ Start", KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0), "To the kick-off", player::toStart);
        toEnd = action("End ▶|", KeyStroke.getKeyStroke(KeyEvent.VK_END, 0), "To the last tick", player::toEnd);
        faster = action("Faster", KeyStroke.getKeyStroke(KeyEvent.VK_PLUS, 0), "Play faster (+)", player::faster);
        slower = action("Slower", KeyStroke.getKeyStroke(KeyEvent.VK_MINUS, 0), "Play slower (−)", player::slower);
        previousGoal = action("Previous goal", KeyStroke.getKeyStroke(KeyEvent.VK_PAGE_UP, 0),
                "To shortly before the previous goal", player::previousGoal);
        nextGoal = action("Next goal", KeyStroke.getKeyStroke(KeyEvent.VK_PAGE_DOWN, 0),
                "To shortly before the next goal", player::nextGoal);
        playButton = button(playPause, "playButton");
        playButton.setPreferredSize(new Dimension(110, playButton.getPreferredSize().height));

        setJMenuBar(menus());
        JPanel content = new JPanel(new BorderLayout(6, 6));
        content.setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        content.add(header(), BorderLayout.NORTH);
        content.add(field, BorderLayout.CENTER);
        content.add(transport(), BorderLayout.SOUTH);
        setContentPane(content);
        bindKeys();

        slider.addChangeListener(e -> {
            if (!updatingControls) {
                player.seek(slider.getValue());
                render();
            }
        });
        speeds.addActionListener(e -> {
            if (!updatingControls && speeds.getSelectedItem() instanceof ReplaySpeed s) {
                player.setSpeed(s);
                render();
            }
        });
        timer = new Timer(FRAME_MS, e -> onTimer());
        timer.setCoalesce(true);
        setDefaultCloseOperation(JFrame.DISPOSE_ON_CLOSE);
        addWindowListener(new java.awt.event.WindowAdapter() {
            @Override
            public void windowClosed(java.awt.event.WindowEvent e) {
                timer.stop();
                onClosed.run();
            }
        });
        render();
        pack();
        java.awt.Rectangle screen = java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds();
        setSize(Math.min(Math.max(getWidth(), 1200), screen.width), Math.min(Math.max(getHeight(), 780), screen.height));
        setMinimumSize(new Dimension(760, 480));
        setLocationByPlatform(true);
    }

    private static String title(RecordedMatch m, Path file) {
        MatchSetup s = m.setup();
        return String.format(Locale.ROOT, "SMAS replay — %s (seed %d, %s vs %s, %s min%s)",
                file.getFileName(), s.seed(), s.west().label(), s.east().label(),
                VariableChart.num(s.minutes()).replaceAll("\\.?0+$", ""), m.truncated() ? ", cut off" : "");
    }

    private Action action(String name, KeyStroke key, String tip, Runnable run) {
        Action a = new AbstractAction(name) {
            @Override
            public void actionPerformed(ActionEvent e) {
                run.run();
                render();
            }
        };
        a.putValue(Action.ACCELERATOR_KEY, key);
        a.putValue(Action.SHORT_DESCRIPTION, tip + " (" + keyText(key) + ")");
        a.putValue(Action.ACTION_COMMAND_KEY, name);
        return a;
    }

    private static String keyText(KeyStroke k) {
        String mods = InputEvent.getModifiersExText(k.getModifiers());
        return (mods.isEmpty() ? "" : mods + "+") + KeyEvent.getKeyText(k.getKeyCode());
    }

    private static JButton button(Action a, String name) {
        JButton b = new JButton(a);
        b.setName(name);
        b.setFocusable(false); // keys go to the window's shortcuts
        return b;
    }

    private JMenuBar menus() {
        JMenuBar bar = new JMenuBar();
        JMenu replay = new JMenu("Replay");
        replay.setMnemonic(KeyEvent.VK_R);
        for (Action a : new Action[] {playPause, stepBack, stepForward, skipBack, skipForward, toStart, toEnd}) {
            replay.add(new JMenuItem(a));
        }
        replay.addSeparator();
        replay.add(new JMenuItem(previousGoal));
        replay.add(new JMenuItem(nextGoal));
        replay.addSeparator();
        replay.add(new JMenuItem(faster));
        replay.add(new JMenuItem(slower));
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
        keys.addActionListener(e -> JOptionPane.showMessageDialog(this, KEYS.replace(" · ", "\n")
                + "\n\nClick or drag the slider to seek; the marks on it are the goals.",
                "Keyboard shortcuts", JOptionPane.INFORMATION_MESSAGE));
        help.add(keys);
        bar.add(replay);
        bar.add(view);
        bar.add(help);
        return bar;
    }

    /** Keys besides the menu accelerators: + as typed on most layouts, the keypad's + and −. */
    private void bindKeys() {
        InputMap in = getRootPane().getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW);
        javax.swing.ActionMap act = getRootPane().getActionMap();
        act.put("faster", faster);
        act.put("slower", slower);
        in.put(KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, 0), "faster");
        in.put(KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, InputEvent.SHIFT_DOWN_MASK), "faster");
        in.put(KeyStroke.getKeyStroke(KeyEvent.VK_PLUS, InputEvent.SHIFT_DOWN_MASK), "faster");
        in.put(KeyStroke.getKeyStroke(KeyEvent.VK_ADD, 0), "faster");
        in.put(KeyStroke.getKeyStroke(KeyEvent.VK_SUBTRACT, 0), "slower");
    }

    private JPanel header() {
        JPanel p = new JPanel(new BorderLayout(6, 4));
        JPanel line = new JPanel();
        line.setLayout(new BoxLayout(line, BoxLayout.X_AXIS));
        MatchSetup s = match.setup();
        JLabel teams = new JLabel(String.format(Locale.ROOT, "<html><font color='#%06x'>■</font> west: %s"
                + " &nbsp; <font color='#%06x'>■</font> east: %s</html>", FieldView.WEST.getRGB() & 0xffffff,
                s.west().label(), FieldView.EAST.getRGB() & 0xffffff, s.east().label()));
        teams.setName("teams");
        line.add(teams);
        line.add(Box.createHorizontalGlue());
        score.setName("score");
        score.setFont(score.getFont().deriveFont(Font.BOLD, 22f));
        clock.setName("clock");
        clock.setFont(new Font(Font.MONOSPACED, Font.BOLD, 20));
        tickLabel.setName("tick");
        tickLabel.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 14));
        state.setName("state");
        state.setFont(state.getFont().deriveFont(Font.BOLD, 14f));
        line.add(score);
        line.add(Box.createHorizontalStrut(18));
        line.add(clock);
        line.add(Box.createHorizontalStrut(12));
        line.add(tickLabel);
        line.add(Box.createHorizontalStrut(12));
        line.add(state);
        p.add(line, BorderLayout.CENTER);
        note.setName("note");
        if (match.note() != null) {
            note.setText(match.note());
            note.setOpaque(true);
            note.setBackground(match.truncated() ? new Color(0xfff3cd) : new Color(0xe8f0fe));
            note.setForeground(match.truncated() ? new Color(0x8a4b00) : new Color(0x1a3d7c));
            note.setBorder(BorderFactory.createEmptyBorder(3, 6, 3, 6));
            p.add(note, BorderLayout.SOUTH);
        }
        return p;
    }

    private JPanel transport() {
        JPanel p = new JPanel(new BorderLayout(4, 2));
        p.add(slider, BorderLayout.NORTH);
        JPanel buttons = new JPanel();
        buttons.setLayout(new BoxLayout(buttons, BoxLayout.X_AXIS));
        buttons.add(button(toStart, "startButton"));
        buttons.add(Box.createHorizontalStrut(4));
        buttons.add(button(skipBack, "skipBackButton"));
        buttons.add(Box.createHorizontalStrut(4));
        buttons.add(button(stepBack, "stepBackButton"));
        buttons.add(Box.createHorizontalStrut(8));
        buttons.add(playButton);
        buttons.add(Box.createHorizontalStrut(8));
        buttons.add(button(stepForward, "stepForwardButton"));
        buttons.add(Box.createHorizontalStrut(4));
        buttons.add(button(skipForward, "skipForwardButton"));
        buttons.add(Box.createHorizontalStrut(4));
        buttons.add(button(toEnd, "endButton"));
        buttons.add(Box.createHorizontalStrut(16));
        buttons.add(new JLabel("Speed "));
        speeds.setName("speed");
        speeds.setFocusable(false);
        speeds.setMaximumSize(speeds.getPreferredSize());
        speeds.setToolTipText("Simulated seconds per second (+/−)");
        buttons.add(speeds);
        buttons.add(Box.createHorizontalGlue());
        JLabel goals = new JLabel(match.goals().isEmpty() ? "no goals" : match.goals().size() == 1 ? "1 goal"
                : match.goals().size() + " goals");
        goals.setName("goalCount");
        buttons.add(goals);
        p.add(buttons, BorderLayout.CENTER);
        JLabel status = new JLabel(String.format(Locale.ROOT, "%s · smas %s · %s clock · rules %s · %s",
                KEYS, match.header().version(), match.setup().lockstep() ? "lockstep" : "realtime",
                match.header().fclDir() == null ? "bundled" : match.header().fclDir(),
                match.truncated() ? "cut off at tick " + match.lastTick() : "complete"));
        status.setName("status");
        status.setForeground(new Color(0x555555));
        status.setFont(status.getFont().deriveFont(Font.PLAIN, 11f));
        p.add(status, BorderLayout.SOUTH);
        return p;
    }

    // ---- time and drawing ----

    private void onTimer() {
        long now = System.nanoTime();
        double elapsed = Math.min(MAX_STEP_SECONDS, (now - lastNanos) / 1e9);
        lastNanos = now;
        if (!slider.getValueIsAdjusting()) {
            player.advance(elapsed);
        }
        render();
    }

    /** Shows the player's tick and brings every label and control in line with the player. */
    private void render() {
        long t = player.tick();
        if (t != shownTick) {
            showTick(t);
        }
        updatingControls = true;
        try {
            if (!slider.getValueIsAdjusting() && slider.getValue() != t) {
                slider.setValue((int) t);
            }
            if (speeds.getSelectedItem() != player.speed()) {
                speeds.setSelectedItem(player.speed());
            }
        } finally {
            updatingControls = false;
        }
        set(score, "West " + match.scoreWest(t) + " : " + match.scoreEast(t) + " East");
        set(clock, MatchClock.of(match.seconds(t), match.seconds(match.lastTick())));
        set(tickLabel, "tick " + t + " / " + match.lastTick());
        String st = player.playing() ? "playing " + player.speed().label()
                : player.atEnd() ? (match.truncated() ? "end of log" : "end of match") : "paused";
        set(state, st);
        String name = player.playing() ? "Pause" : "Play";
        if (!name.equals(playPause.getValue(Action.NAME))) {
            playPause.putValue(Action.NAME, name);
        }
        stepBack.setEnabled(t > 0);
        skipBack.setEnabled(t > 0);
        toStart.setEnabled(t > 0);
        stepForward.setEnabled(t < match.lastTick());
        skipForward.setEnabled(t < match.lastTick());
        toEnd.setEnabled(t < match.lastTick());
        faster.setEnabled(player.speed() != player.speed().faster());
        slower.setEnabled(player.speed() != player.speed().slower());
        if (player.playing() && !timer.isRunning()) {
            lastNanos = System.nanoTime();
            timer.start();
        } else if (!player.playing() && timer.isRunning()) {
            timer.stop();
        }
    }

    /** Draws tick {@code t} with trails of the ticks before it (all of them, whatever the speed). */
    private void showTick(long t) {
        long from;
        if (shownTick >= 0 && t > shownTick && t - shownTick <= Trails.LENGTH) {
            from = shownTick + 1;
        } else {
            field.clearTrails();
            from = Math.max(0, t - Trails.LENGTH + 1);
        }
        for (long k = from; k < t; k++) {
            field.trail(match.snapshot(k));
        }
        field.show(match.snapshot(t));
        shownTick = t;
    }

    private static void set(JLabel l, String text) {
        if (!text.equals(l.getText())) {
            l.setText(text);
        }
    }

    private String describeTick(long tick) {
        return MatchClock.format(match.seconds(tick)) + " · tick " + tick;
    }

    private String describeGoal(long index) {
        List<Goal> goals = match.goals();
        Goal g = goals.get((int) index);
        int w = 0;
        int e = 0;
        for (int i = 0; i <= index; i++) {
            if (goals.get(i).side() == Side.WEST) {
                w++;
            } else {
                e++;
            }
        }
        return String.format(Locale.ROOT, "%s %s scores: %d-%d (tick %d)", MatchClock.format(match.seconds(g.tick())),
                g.side() == Side.WEST ? "west" : "east", w, e, g.tick());
    }

    // ---- for tests and screenshots (Swing thread) ----

    ReplayPlayer player() {
        return player;
    }

    FieldView field() {
        return field;
    }

    SeekSlider slider() {
        return slider;
    }

    JButton playButton() {
        return playButton;
    }

    JComboBox<ReplaySpeed> speeds() {
        return speeds;
    }

    String scoreText() {
        return score.getText();
    }

    String clockText() {
        return clock.getText();
    }

    String tickText() {
        return tickLabel.getText();
    }

    String stateText() {
        return state.getText();
    }

    String noteText() {
        return note.getText();
    }

    boolean timerRunning() {
        return timer.isRunning();
    }
}
