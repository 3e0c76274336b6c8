package org.smas.sim.series;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.smas.geom.Field;
import org.smas.protocol.ObjectIds;

/**
 * The file of {@code smas sim --scenarios FILE}: a JSON object whose {@code situations} array holds, in play
 * order, objects like
 * <pre>{"number": 1, "seed": 7, "ball": [x, y], "robots": [{"id": 8, "x": x, "y": y, "heading": h}, …],
 *  "frozen": [6, 7], "kick_within_s": 6}</pre>
 * ({@code number} and {@code seed} optional: the position in the file and the simulator's seed). Everything is
 * checked on reading, so a bad file stops the simulator before it opens a port.
 */
public final class SituationFile {
    private static final ObjectMapper JSON = new ObjectMapper();

    private SituationFile() {
    }

    /** @throws IllegalArgumentException naming the file, the situation and what is wrong */
    public static List<Situation> read(Path file, long defaultSeed) {
        JsonNode root;
        try {
            root = JSON.readTree(Files.readString(file));
        } catch (IOException e) {
            throw new IllegalArgumentException("--scenarios " + file + ": cannot read: " + e.getMessage());
        }
        try {
            return parse(root, defaultSeed);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("--scenarios " + file + ": " + e.getMessage());
        }
    }

    static List<Situation> parse(JsonNode root, long defaultSeed) {
        JsonNode list = root == null ? null : root.get("situations");
        require(list != null && list.isArray() && !list.isEmpty(), "needs a non-empty \"situations\" array");
        List<Situation> out = new ArrayList<>();
        for (int i = 0; i < list.size(); i++) {
            try {
                out.add(situation(list.get(i), i + 1, defaultSeed));
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException("situation " + (i + 1) + ": " + e.getMessage());
            }
        }
        return out;
    }

    private static Situation situation(JsonNode s, int position, long defaultSeed) {
        require(s.isObject(), "must be an object");
        JsonNode ball = s.get("ball");
        require(ball != null && ball.isArray() && ball.size() == 2, "\"ball\" must be [x, y]");
        double bx = number(ball.get(0), "ball x"), by = number(ball.get(1), "ball y");
        requireOnField(bx, by, "the ball");
        List<Situation.Placement> robots = new ArrayList<>();
        Set<Integer> placed = new HashSet<>();
        for (JsonNode r : array(s, "robots")) {
            int id = robotId(r.get("id"));
            require(placed.add(id), "robot " + id + " is placed twice");
            double x = number(r.get("x"), "robot " + id + " x"), y = number(r.get("y"), "robot " + id + " y");
            requireOnField(x, y, "robot " + id);
            robots.add(new Situation.Placement(id, x, y, number(r.get("heading"), "robot " + id + " heading")));
        }
        Set<Integer> frozen = new HashSet<>();
        for (JsonNode f : array(s, "frozen")) {
            frozen.add(robotId(f));
        }
        double kickWithin = number(s.get("kick_within_s"), "kick_within_s");
        require(kickWithin > 0, "kick_within_s must be positive, got " + kickWithin);
        int number = s.has("number") ? s.get("number").asInt() : position;
        long seed = s.has("seed") ? s.get("seed").asLong() : defaultSeed;
        return new Situation(number, seed, bx, by, robots, frozen, kickWithin);
    }

    private static ArrayNode array(JsonNode s, String name) {
        JsonNode a = s.get(name);
        if (a == null) {
            return JSON.createArrayNode();
        }
        require(a.isArray(), "\"" + name + "\" must be an array");
        return (ArrayNode) a;
    }

    private static int robotId(JsonNode n) {
        require(n != null && n.canConvertToInt() && ObjectIds.isRobot(n.asInt()),
                "robot ids are " + ObjectIds.WEST_FIRST + ".." + ObjectIds.EAST_LAST + ", got " + n);
        return n.asInt();
    }

    private static double number(JsonNode n, String what) {
        require(n != null && n.isNumber() && Double.isFinite(n.asDouble()), what + " must be a number");
        return n.asDouble();
    }

    private static void requireOnField(double x, double y, String what) {
        require(Field.inside(x, y), what + " at (" + x + ", " + y + ") is off the field");
    }

    private static void require(boolean ok, String message) {
        if (!ok) {
            throw new IllegalArgumentException(message);
        }
    }

    /** The file text for these situations (what {@link #read} reads back). */
    public static String write(List<Situation> situations) {
        ObjectNode root = JSON.createObjectNode();
        ArrayNode list = root.putArray("situations");
        for (Situation s : situations) {
            ObjectNode o = list.addObject();
            o.put("number", s.number());
            o.put("seed", s.seed());
            o.putArray("ball").add(s.ballX()).add(s.ballY());
            ArrayNode robots = o.putArray("robots");
            for (Situation.Placement p : s.robots()) {
                robots.addObject().put("id", p.id()).put("x", p.x()).put("y", p.y()).put("heading", p.heading());
            }
            ArrayNode frozen = o.putArray("frozen");
            s.frozen().stream().sorted().forEach(frozen::add);
            o.put("kick_within_s", s.kickWithinSeconds());
        }
        return root.toPrettyString();
    }
}
