package org.smas.ui.panel;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.swing.table.AbstractTableModel;
import org.smas.coach.permits.PermitView;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.net.ActionIntake;

/** The five team slots of the coached side, one row each. Swing thread only. */
final class SlotTableModel extends AbstractTableModel {
    static final String[] COLUMNS = {"Robot", "Link", "Remote address", "Role", "Answered", "Last resp.", "Refused",
        "Superseded"};
    /** Actions refused (bad codes, values or senders): a user should look at a count above 0. */
    static final int REFUSED = 6;
    /** Actions that only lost to a newer answer: harmless, shown muted. */
    static final int SUPERSEDED = 7;

    private final List<TeamSlot> rows = new ArrayList<>();

    SlotTableModel(Side side) {
        int first = ObjectIds.firstId(side);
        for (int i = 0; i < ObjectIds.TEAM_SIZE; i++) {
            rows.add(new TeamSlot(first + i, TeamSlot.Link.FREE, "", "", 0, -1, DropCounts.none(), false, false));
        }
    }

    /** Refreshes every row from the coach's permits (empty when it does not run) and the simulator's counters. */
    void update(List<PermitView> permits, WorldSnapshot snapshot, ActionIntake intake) {
        for (int i = 0; i < rows.size(); i++) {
            int id = rows.get(i).robotId();
            PermitView permit = null;
            for (PermitView p : permits) {
                if (p.robotId() == id) {
                    permit = p;
                }
            }
            TeamSlot next = TeamSlot.of(id, permit, snapshot == null ? null : snapshot.robot(id), intake);
            if (!next.equals(rows.get(i))) {
                rows.set(i, next);
                fireTableRowsUpdated(i, i);
            }
        }
    }

    TeamSlot slot(int row) {
        return rows.get(row);
    }

    /** Slots whose robot control system is connected now. */
    int connected() {
        int n = 0;
        for (TeamSlot s : rows) {
            if (s.connected()) {
                n++;
            }
        }
        return n;
    }

    /** Slots whose robot subscribed to vision frames (with a permit from this coach or another). */
    int subscribed() {
        int n = 0;
        for (TeamSlot s : rows) {
            if (s.subscribed()) {
                n++;
            }
        }
        return n;
    }

    @Override
    public int getRowCount() {
        return rows.size();
    }

    @Override
    public int getColumnCount() {
        return COLUMNS.length;
    }

    @Override
    public String getColumnName(int column) {
        return COLUMNS[column];
    }

    @Override
    public Class<?> getColumnClass(int column) {
        return column == 0 || column == 4 || column == REFUSED || column == SUPERSEDED ? Long.class : String.class;
    }

    @Override
    public Object getValueAt(int row, int column) {
        TeamSlot s = rows.get(row);
        return switch (column) {
            case 0 -> (long) s.robotId();
            case 1 -> s.failsafe() && s.connected() ? "connected (stopped)" : s.link().text;
            case 2 -> s.address();
            case 3 -> s.role();
            case 4 -> s.answered();
            case 5 -> s.lastResponseMs() < 0 ? "" : String.format(Locale.ROOT, "%.1f ms", s.lastResponseMs());
            case REFUSED -> s.drops().refused();
            default -> s.drops().superseded();
        };
    }

    /** The drops by cause behind a drop column's cell (HTML), or {@code null} for the other columns. */
    String dropDetail(int row, int column) {
        DropCounts d = rows.get(row).drops();
        return column == REFUSED ? d.refusedDetail() : column == SUPERSEDED ? d.supersededDetail() : null;
    }
}
