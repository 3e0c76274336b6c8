package org.smas.fcl.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** Evaluates a block for one set of inputs, or for every row of a CSV file. */
@Command(name = "eval", mixinStandardHelpOptions = true,
        description = {"Evaluate a function block: prints output=value per output, one per line.",
                "With --csv, evaluates every row of a CSV whose header names the inputs and prints the same CSV "
                        + "with one column appended per output."})
final class EvalCommand implements Callable<Integer> {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @CommandLine.Mixin
    BlockInputs in;

    @Option(names = "--csv", paramLabel = "IN.csv", description = "evaluate every row of this CSV")
    Path csv;

    @Override
    public Integer call() throws IOException {
        CommandLine cmd = spec.commandLine();
        if (csv != null && !in.assignments.isEmpty()) {
            throw new CommandLine.ParameterException(cmd, "give either --csv or name=value inputs, not both");
        }
        if (csv != null && !Files.isRegularFile(csv)) {
            throw new CommandLine.ParameterException(cmd, "no such file: " + csv);
        }
        CompiledBlock fb = in.loadOrReport(cmd);
        if (fb == null) {
            return 1;
        }
        PrintWriter out = cmd.getOut();
        FuzzyEvaluator e = fb.newEvaluator(in.mode);
        if (csv != null) {
            CsvTable table = CsvTable.read(cmd, csv, fb);
            table.evaluate(e, out);
        } else {
            InputAssignments.parse(cmd, fb, in.assignments).applyTo(e);
            e.evaluate();
            for (int o = 0; o < fb.outputs().size(); o++) {
                out.println(fb.outputs().get(o).name() + "=" + e.output(o));
            }
        }
        out.flush();
        return 0;
    }

    /** A CSV of input rows, fully read and checked before anything is printed. */
    static final class CsvTable {
        private final String header;
        private final List<String> lines;
        private final int[] columnOfInput;
        private final double[][] rows;

        private CsvTable(String header, List<String> lines, int[] columnOfInput, double[][] rows) {
            this.header = header;
            this.lines = lines;
            this.columnOfInput = columnOfInput;
            this.rows = rows;
        }

        static CsvTable read(CommandLine cmd, Path csv, CompiledBlock fb) throws IOException {
            List<String> all = Files.readAllLines(csv, StandardCharsets.UTF_8);
            List<String> lines = new ArrayList<>();
            List<Integer> lineNumbers = new ArrayList<>();
            String header = null;
            for (int i = 0; i < all.size(); i++) {
                String l = all.get(i);
                if (l.isBlank()) {
                    continue;
                }
                if (header == null) {
                    header = l;
                } else {
                    lines.add(l);
                    lineNumbers.add(i + 1);
                }
            }
            if (header == null) {
                throw new CommandLine.ParameterException(cmd, csv + ": empty file (expected a header line)");
            }
            String[] names = header.split(",", -1);
            int n = fb.inputs().size();
            int[] columnOf = new int[n];
            List<String> missing = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                columnOf[i] = -1;
                for (int c = 0; c < names.length; c++) {
                    if (names[c].trim().equalsIgnoreCase(fb.inputs().get(i).name())) {
                        columnOf[i] = c;
                        break;
                    }
                }
                if (columnOf[i] < 0) {
                    missing.add(fb.inputs().get(i).name());
                }
            }
            if (!missing.isEmpty()) {
                throw new CommandLine.ParameterException(cmd, csv + ": header has no column for input(s) "
                        + String.join(", ", missing));
            }
            double[][] rows = new double[lines.size()][n];
            for (int r = 0; r < lines.size(); r++) {
                String[] cells = lines.get(r).split(",", -1);
                if (cells.length != names.length) {
                    throw new CommandLine.ParameterException(cmd, csv + ":" + lineNumbers.get(r) + ": expected "
                            + names.length + " columns, found " + cells.length);
                }
                for (int i = 0; i < n; i++) {
                    String cell = cells[columnOf[i]].trim();
                    try {
                        rows[r][i] = Double.parseDouble(cell);
                    } catch (NumberFormatException e) {
                        throw new CommandLine.ParameterException(cmd, csv + ":" + lineNumbers.get(r) + ": column "
                                + names[columnOf[i]].trim() + ": not a number: '" + cell + "'");
                    }
                }
            }
            return new CsvTable(header, lines, columnOf, rows);
        }

        void evaluate(FuzzyEvaluator e, PrintWriter out) {
            CompiledBlock fb = e.block();
            StringBuilder sb = new StringBuilder(header);
            for (int o = 0; o < fb.outputs().size(); o++) {
                sb.append(',').append(fb.outputs().get(o).name());
            }
            out.println(sb);
            for (int r = 0; r < rows.length; r++) {
                for (int i = 0; i < columnOfInput.length; i++) {
                    e.setInput(i, rows[r][i]);
                }
                e.evaluate();
                sb.setLength(0);
                sb.append(lines.get(r));
                for (int o = 0; o < fb.outputs().size(); o++) {
                    sb.append(',').append(e.output(o));
                }
                out.println(sb);
            }
        }
    }
}
