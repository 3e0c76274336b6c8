package org.smas.fcl;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** The read-only reference data under {@code smas.shared} (fallback: ../shared next to the repository). */
final class SharedRef {
    private SharedRef() {
    }

    static Path fis() {
        String prop = System.getProperty("smas.shared");
        Path base = prop != null ? Path.of(prop) : Path.of("..", "..", "shared");
        if (!Files.isDirectory(base) && prop == null) {
            base = Path.of("..", "shared");
        }
        return base.resolve("ref").resolve("fis");
    }

    /** A numeric CSV: header names and rows. */
    record Csv(List<String> header, List<double[]> rows) {
        int column(String name) {
            int c = header.indexOf(name);
            if (c < 0) {
                throw new IllegalArgumentException("no column " + name + " in " + header);
            }
            return c;
        }
    }

    static Csv csv(String name) throws IOException {
        List<String> lines = Files.readAllLines(fis().resolve(name));
        List<String> header = List.of(lines.get(0).split(","));
        List<double[]> rows = new ArrayList<>();
        for (String l : lines.subList(1, lines.size())) {
            if (l.isBlank()) {
                continue;
            }
            String[] p = l.split(",");
            double[] r = new double[p.length];
            for (int i = 0; i < p.length; i++) {
                r[i] = Double.parseDouble(p[i]);
            }
            rows.add(r);
        }
        return new Csv(header, rows);
    }
}
