package org.smas.fcl;

import java.io.IOException;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** The reference outputs of the two rule bases (testdata/fis, put on the test classpath by the pom). */
public final class ReferenceData {
    private ReferenceData() {
    }

    /** The folder of the reference rule files and CSVs; a directory, since test classes run unpacked. */
    public static Path fis() {
        URL url = ReferenceData.class.getResource("/testdata/fis/ballPassing.fcl");
        if (url == null) {
            throw new IllegalStateException("testdata/fis is not on the test classpath");
        }
        try {
            return Path.of(url.toURI()).getParent();
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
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
