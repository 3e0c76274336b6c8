package org.smas.rcs.behaviour;

import java.util.List;

import org.smas.geom.Angles;
import org.smas.geom.BallTrack;
import org.smas.geom.Field;
import org.smas.geom.Vec2;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;

/**
 * One robot's view of a vision frame, TeamBots style: every object as a vector from me ("egocentric"),
 * plus my own position and heading.
 *
 * <p>Everything is in the <em>team frame</em>: for an east robot the field is mirrored through the centre
 * (x → −x, y → −y, heading + π), so behaviour code always defends −x and attacks +x. Egocentric vectors keep
 * the team frame's axes (they are not rotated by my heading).
 *
 * <p>One instance per brain, refilled by {@link #update(VisionFrame)}; arrays are reused. It also keeps the
 * previous ball position to estimate the ball's velocity (the vision system has no velocity sensor).
 */
public final class WorldView {

    private static final Vec2 OUR_GOAL = new Vec2(-Field.HALF_LENGTH, 0);
    private static final Vec2 THEIR_GOAL = new Vec2(Field.HALF_LENGTH, 0);

    private final int myId;
    private final boolean mirrored;
    private final int firstMate;
    private final int firstOpponent;

    private Vec2 me = Vec2.ZERO;
    private double heading;
    private Vec2 ballAbs = Vec2.ZERO;
    private Vec2 ball = Vec2.ZERO;
    private Vec2 ballVelocity = Vec2.ZERO;
    private Vec2 ourGoal = OUR_GOAL;
    private Vec2 theirGoal = THEIR_GOAL;

    private final int[] mateIds = new int[ObjectIds.TEAM_SIZE - 1];
    private final Vec2[] matesAbs = new Vec2[ObjectIds.TEAM_SIZE - 1];
    private final Vec2[] mates = new Vec2[ObjectIds.TEAM_SIZE - 1];
    private int mateCount;
    private final int[] oppIds = new int[ObjectIds.TEAM_SIZE];
    private final Vec2[] oppsAbs = new Vec2[ObjectIds.TEAM_SIZE];
    private final Vec2[] opps = new Vec2[ObjectIds.TEAM_SIZE];
    private int oppCount;

    private boolean ballSeen;
    private final BallTrack ballTrack = new BallTrack();

    public WorldView(int robotId) {
        Side side = ObjectIds.sideOf(robotId);
        this.myId = robotId;
        this.mirrored = side == Side.EAST;
        this.firstMate = ObjectIds.firstId(side);
        this.firstOpponent = ObjectIds.firstId(side.other());
    }

    /**
     * Rebuilds the view from a frame. Returns false (and leaves the view as it was) when I am not in the frame.
     */
    public boolean update(VisionFrame frame) {
        List<SeenObject> objects = frame.objects();
        SeenObject mine = null;
        for (int i = 0, n = objects.size(); i < n; i++) {
            if (objects.get(i).id() == myId) {
                mine = objects.get(i);
                break;
            }
        }
        if (mine == null) {
            return false;
        }
        me = toTeam(mine.x(), mine.y());
        heading = Angles.normalize(mirrored ? mine.heading() + Math.PI : mine.heading());
        mateCount = 0;
        oppCount = 0;
        ballSeen = false;
        for (int i = 0, n = objects.size(); i < n; i++) {
            SeenObject o = objects.get(i);
            int id = o.id();
            if (id == myId) {
                continue;
            }
            if (id == ObjectIds.BALL) {
                ballAbs = toTeam(o.x(), o.y());
                ballSeen = true;
            } else if (id >= firstMate && id < firstMate + ObjectIds.TEAM_SIZE) {
                if (mateCount < mates.length) {
                    Vec2 abs = toTeam(o.x(), o.y());
                    mateIds[mateCount] = id;
                    matesAbs[mateCount] = abs;
                    mates[mateCount] = abs.minus(me);
                    mateCount++;
                }
            } else if (id >= firstOpponent && id < firstOpponent + ObjectIds.TEAM_SIZE) {
                if (oppCount < opps.length) {
                    Vec2 abs = toTeam(o.x(), o.y());
                    oppIds[oppCount] = id;
                    oppsAbs[oppCount] = abs;
                    opps[oppCount] = abs.minus(me);
                    oppCount++;
                }
            }
        }
        // an unseen ball stays where it was last seen
        ball = ballAbs.minus(me);
        ourGoal = OUR_GOAL.minus(me);
        theirGoal = THEIR_GOAL.minus(me);
        updateBallVelocity(frame.tick());
        return true;
    }

    private void updateBallVelocity(long tick) {
        ballTrack.update(ballAbs.x(), ballAbs.y(), tick);
        ballVelocity = new Vec2(ballTrack.vx(), ballTrack.vy());
    }

    /** A field point (as in frames and instructions) in my team frame. */
    public Vec2 teamPoint(double x, double y) {
        return toTeam(x, y);
    }

    private Vec2 toTeam(double x, double y) {
        return mirrored ? new Vec2(-x, -y) : new Vec2(x, y);
    }

    /** Team-frame heading to field heading. */
    double toFieldHeading(double teamHeading) {
        return Angles.positive(mirrored ? teamHeading + Math.PI : teamHeading);
    }

    public int myId() {
        return myId;
    }

    public boolean mirrored() {
        return mirrored;
    }

    /** My position, team frame. */
    public Vec2 me() {
        return me;
    }

    /** My heading, team frame, (−π, π]. */
    public double heading() {
        return heading;
    }

    /** Vector from me to the ball. */
    public Vec2 ball() {
        return ball;
    }

    /** The ball's position, team frame. */
    public Vec2 ballAbs() {
        return ballAbs;
    }

    /** Whether the last frame showed the ball (else {@link #ballAbs()} is its last known place). */
    public boolean ballSeen() {
        return ballSeen;
    }

    /** Estimated ball velocity, units per second, team frame. */
    public Vec2 ballVelocity() {
        return ballVelocity;
    }

    /** Vector from me to the centre of the goal we defend. */
    public Vec2 ourGoal() {
        return ourGoal;
    }

    /** Vector from me to the centre of the goal we attack. */
    public Vec2 theirGoal() {
        return theirGoal;
    }

    public int teammateCount() {
        return mateCount;
    }

    public int teammateId(int i) {
        return mateIds[i];
    }

    /** Vector from me to teammate {@code i}. */
    public Vec2 teammate(int i) {
        return mates[i];
    }

    public Vec2 teammateAbs(int i) {
        return matesAbs[i];
    }

    /** Index of the teammate with this robot id, or −1. */
    public int teammateIndex(int robotId) {
        for (int i = 0; i < mateCount; i++) {
            if (mateIds[i] == robotId) {
                return i;
            }
        }
        return -1;
    }

    public int opponentCount() {
        return oppCount;
    }

    public int opponentId(int i) {
        return oppIds[i];
    }

    /** Vector from me to opponent {@code i}. */
    public Vec2 opponent(int i) {
        return opps[i];
    }

    public Vec2 opponentAbs(int i) {
        return oppsAbs[i];
    }

    /** A team-frame point as a vector from me. */
    public Vec2 fromMe(Vec2 abs) {
        return abs.minus(me);
    }

    /**
     * Whether I am at least as near the ball as every teammate (ties go to the lower id, so exactly one robot
     * of a team answers yes).
     */
    public boolean nearestTeammateToBall() {
        double mine = ball.r2();
        for (int i = 0; i < mateCount; i++) {
            double d = matesAbs[i].minus(ballAbs).r2();
            if (d < mine || (d == mine && mateIds[i] < myId)) {
                return false;
            }
        }
        return true;
    }

    /**
     * Whether an opponent has the ball: it is within {@code reach} of the ball and nearer to it than I and every
     * teammate are.
     */
    public boolean opponentHasBall(double reach) {
        int o = opponentNearest(ballAbs);
        if (o < 0) {
            return false;
        }
        double theirs = oppsAbs[o].minus(ballAbs).r2();
        if (theirs > reach * reach || theirs >= ball.r2()) {
            return false;
        }
        for (int i = 0; i < mateCount; i++) {
            if (matesAbs[i].minus(ballAbs).r2() <= theirs) {
                return false;
            }
        }
        return true;
    }

    /** Index of the opponent nearest to a team-frame point, or −1 when none is seen. */
    public int opponentNearest(Vec2 abs) {
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int i = 0; i < oppCount; i++) {
            double d = oppsAbs[i].minus(abs).r2();
            if (d < bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    /** Index of the teammate nearest to a team-frame point, or −1 when none is seen. */
    public int teammateNearest(Vec2 abs) {
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int i = 0; i < mateCount; i++) {
            double d = matesAbs[i].minus(abs).r2();
            if (d < bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }
}
