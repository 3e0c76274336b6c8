package org.smas.report;

import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.PropertyNamingStrategies;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Map;

/** Reads and writes the report records as JSON: snake_case keys in component order, indented. */
public final class ReportJson {
    private static final ObjectMapper MAPPER = new ObjectMapper()
            .setPropertyNamingStrategy(PropertyNamingStrategies.SNAKE_CASE)
            .enable(SerializationFeature.INDENT_OUTPUT)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES);

    private ReportJson() {
    }

    public static String toJson(Object report) {
        try {
            return MAPPER.writeValueAsString(report);
        } catch (IOException e) {
            throw new IllegalStateException("report is not serialisable", e);
        }
    }

    public static void write(Path file, Object report) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        // written beside it and moved in place, so a reader never sees half a report
        Path part = file.resolveSibling(file.getFileName() + ".part");
        Files.writeString(part, toJson(report) + "\n");
        Files.move(part, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }

    public static <T> T read(Path file, Class<T> type) throws IOException {
        T t = MAPPER.readValue(file.toFile(), type);
        if (t == null) {
            throw new IOException(file + " holds no report");
        }
        return t;
    }

    /** A report as the tree of maps and lists its JSON would be (for a view that reads it by key). */
    @SuppressWarnings("unchecked")
    public static Map<String, Object> asMap(Object report) {
        return MAPPER.convertValue(report, Map.class);
    }

    /** A report (or a part of one) as a JSON tree. */
    public static <T extends JsonNode> T asTree(Object report) {
        return MAPPER.valueToTree(report);
    }

    public static <T> T fromTree(JsonNode tree, Class<T> type) {
        try {
            return MAPPER.treeToValue(tree, type);
        } catch (IOException e) {
            throw new IllegalArgumentException("not a " + type.getSimpleName() + ": " + e.getMessage(), e);
        }
    }
}
