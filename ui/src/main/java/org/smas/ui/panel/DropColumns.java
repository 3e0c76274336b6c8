package org.smas.ui.panel;

import java.awt.Color;
import java.awt.Component;
import javax.swing.JLabel;
import javax.swing.JTable;
import javax.swing.table.DefaultTableCellRenderer;

/**
 * Draws the slot table's two drop columns: refused actions in red once there are any, harmless superseded ones
 * muted; each cell's tooltip lists its drops by cause.
 */
final class DropColumns extends DefaultTableCellRenderer {
    static final Color WORRYING = new Color(0xc62828);
    static final Color MUTED = new Color(0x9e9e9e);

    private final SlotTableModel model;

    private DropColumns(SlotTableModel model) {
        this.model = model;
        setHorizontalAlignment(JLabel.RIGHT);
    }

    /** Puts the renderer on the table's drop columns. */
    static void install(JTable table, SlotTableModel model) {
        DropColumns r = new DropColumns(model);
        table.getColumnModel().getColumn(SlotTableModel.REFUSED).setCellRenderer(r);
        table.getColumnModel().getColumn(SlotTableModel.SUPERSEDED).setCellRenderer(r);
    }

    @Override
    public Component getTableCellRendererComponent(JTable table, Object value, boolean selected, boolean focused,
                                                   int row, int column) {
        Component c = super.getTableCellRendererComponent(table, value, selected, focused, row, column);
        int modelColumn = table.convertColumnIndexToModel(column);
        int modelRow = table.convertRowIndexToModel(row);
        if (!selected) {
            boolean refused = modelColumn == SlotTableModel.REFUSED && value instanceof Long n && n > 0;
            c.setForeground(modelColumn == SlotTableModel.SUPERSEDED ? MUTED
                    : refused ? WORRYING : table.getForeground());
        }
        setToolTipText(model.dropDetail(modelRow, modelColumn));
        return c;
    }
}
