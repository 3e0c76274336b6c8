package org.smas.coach.world;

import org.smas.geom.BallTrack;
import org.smas.geom.Field;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;

/**
 * The coach's picture of the field, rebuilt from each vision frame, in <em>team-relative</em> coordinates:
 * our goal is always at (−length/2, 0) and we always attack towards +x. Frames speak from the west team's
 * point of view; for the east team every position is mirrored through the centre and ids 11–15 are ours.
 *
 * <p>Robots are addressed by slot 0..4 (slot = id − first id of the team); {@link #ourId(int)} gives the
 * wire id back. An object missing from a frame keeps its last known position; one never seen is absent.
 * Primitive arrays, no allocation per frame.
 */
public final class WorldModel {

    private final Side side;
    private final int firstOurId;
    private final int firstTheirId;
    private final double[] ourX = new double[ObjectIds.TEAM_SIZE];
    private final double[] ourY = new double[ObjectIds.TEAM_SIZE];
    private final boolean[] ourKnown = new boolean[ObjectIds.TEAM_SIZE];
    private final double[] theirX = new double[ObjectIds.TEAM_SIZE];
    private final double[] theirY = new double[ObjectIds.TEAM_SIZE];
    private final boolean[] theirKnown = new boolean[ObjectIds.TEAM_SIZE];
    private double ballX;
    private double ballY;
    private boolean ballKnown;
    private final BallTrack ballTrack = new BallTrack();
    private long frameTag = -1;
    private long frames;
    private GameState state;

    public WorldModel(Side side) {
        this.side = side;
        this.firstOurId = ObjectIds.firstId(side);
        this.firstTheirId = ObjectIds.firstId(side.other());
    }

    /** Takes in one frame. */
    public void update(VisionFrame frame) {
        double mirror = side == Side.WEST ? 1 : -1;
        for (SeenObject o : frame.objects()) {
            int id = o.id();
            double x = o.x() * mirror;
            double y = o.y() * mirror;
            if (id == ObjectIds.BALL) {
                ballTrack.update(x, y, frame.tick());
                ballX = x;
                ballY = y;
                ballKnown = true;
            } else if (ObjectIds.isRobot(id)) {
                if (ObjectIds.sideOf(id) == side) {
                    int s = id - firstOurId;
                    ourX[s] = x;
                    ourY[s] = y;
                    ourKnown[s] = true;
                } else {
                    int s = id - firstTheirId;
                    theirX[s] = x;
                    theirY[s] = y;
                    theirKnown[s] = true;
                }
            }
        }
        frameTag = frame.tag();
        if (frame.state() != null) {
            state = frame.state();
        }
        frames++;
    }

    /** Places one of our robots directly (team-relative coordinates), for building situations. */
    public WorldModel placeOurs(int robotId, double x, double y) {
        int s = ourSlot(robotId);
        ourX[s] = x;
        ourY[s] = y;
        ourKnown[s] = true;
        return this;
    }

    /** Places an opponent directly (team-relative coordinates). */
    public WorldModel placeTheirs(int robotId, double x, double y) {
        int s = robotId - firstTheirId;
        if (s < 0 || s >= ObjectIds.TEAM_SIZE) {
            throw new IllegalArgumentException("robot " + robotId + " is not an opponent of the " + side + " team");
        }
        theirX[s] = x;
        theirY[s] = y;
        theirKnown[s] = true;
        return this;
    }

    /** Places the ball directly (team-relative coordinates). */
    public WorldModel placeBall(double x, double y) {
        ballX = x;
        ballY = y;
        ballKnown = true;
        return this;
    }

    /** Slot 0..4 of one of our robot ids; rejects other ids. */
    public int ourSlot(int robotId) {
        int s = robotId - firstOurId;
        if (s < 0 || s >= ObjectIds.TEAM_SIZE) {
            throw new IllegalArgumentException("robot " + robotId + " is not on the " + side + " team");
        }
        return s;
    }

    public int ourId(int slot) {
        return firstOurId + slot;
    }

    int theirId(int slot) {
        return firstTheirId + slot;
    }

    public boolean ourKnown(int slot) {
        return ourKnown[slot];
    }

    public double ourX(int slot) {
        return ourX[slot];
    }

    public double ourY(int slot) {
        return ourY[slot];
    }

    public boolean theirKnown(int slot) {
        return theirKnown[slot];
    }

    public double theirX(int slot) {
        return theirX[slot];
    }

    public double theirY(int slot) {
        return theirY[slot];
    }

    public boolean ballKnown() {
        return ballKnown;
    }

    public double ballX() {
        return ballX;
    }

    public double ballY() {
        return ballY;
    }

    /** Tag of the last frame taken in, or −1. */
    public long frameTag() {
        return frameTag;
    }

    /** Frames taken in so far. */
    long frames() {
        return frames;
    }

    /** Last game state a frame announced, or {@code null}. */
    public GameState state() {
        return state;
    }

    /** Squared distance of our robot in {@code slot} to a point. */
    public double ourDistance2(int slot, double x, double y) {
        double dx = ourX[slot] - x, dy = ourY[slot] - y;
        return dx * dx + dy * dy;
    }

    /** Distance of our robot in {@code slot} to the centre of our goal. */
    public double ourDistanceToOwnGoal(int slot) {
        return Math.sqrt(ourDistance2(slot, -Field.HALF_LENGTH, 0));
    }

    /** A team-relative coordinate (x or y) in field coordinates, as vision frames and instructions carry them. */
    public double toField(double teamCoordinate) {
        return side == Side.WEST ? teamCoordinate : -teamCoordinate;
    }

    /** The ball's velocity, team-relative (units/s), from the frames it was seen in. */
    public double ballVx() {
        return ballTrack.vx();
    }

    public double ballVy() {
        return ballTrack.vy();
    }

    /** Slot of our known robot nearest the ball, or −1 (ties: lower slot). */
    public int ourNearestToBall() {
        if (!ballKnown) {
            return -1;
        }
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (ourKnown[s]) {
                double d = ourDistance2(s, ballX, ballY);
                if (d < bestD) {
                    bestD = d;
                    best = s;
                }
            }
        }
        return best;
    }

    /** Slot of the known opponent nearest the ball, or −1. */
    private int theirNearestToBall() {
        if (!ballKnown) {
            return -1;
        }
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (theirKnown[s]) {
                double dx = theirX[s] - ballX, dy = theirY[s] - ballY;
                double d = dx * dx + dy * dy;
                if (d < bestD) {
                    bestD = d;
                    best = s;
                }
            }
        }
        return best;
    }

    /**
     * DESIGN.md §4 step 1: we control the ball when our robot nearest to it is strictly closer than their
     * nearest (no opponent seen: we control it as soon as we have a robot).
     */
    public boolean weControlBall() {
        int ours = ourNearestToBall();
        if (ours < 0) {
            return false;
        }
        int theirs = theirNearestToBall();
        if (theirs < 0) {
            return true;
        }
        double dx = theirX[theirs] - ballX, dy = theirY[theirs] - ballY;
        return ourDistance2(ours, ballX, ballY) < dx * dx + dy * dy;
    }
}
