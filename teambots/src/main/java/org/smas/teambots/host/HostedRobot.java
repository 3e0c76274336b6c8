package org.smas.teambots.host;

import EDU.cmu.cs.coral.util.TBDictionary;
import EDU.gatech.cc.is.abstractrobot.Simple;
import EDU.gatech.cc.is.abstractrobot.SocSmall;
import EDU.gatech.cc.is.communication.CommunicationException;
import EDU.gatech.cc.is.communication.Message;
import EDU.gatech.cc.is.util.CircularBufferEnumeration;
import EDU.gatech.cc.is.util.Units;
import EDU.gatech.cc.is.util.Vec2;
import java.awt.Color;
import org.smas.geom.Field;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.sim.play.RobotCommand;

/**
 * One simulator robot as a TeamBots team sees it ({@code SocSmall}): sensors read the side's {@link FieldView}
 * (egocentric vectors in global axes, as TeamBots defines them), actuators record what the team asks for, and
 * {@link #command()} turns that into the simulator's command for the tick.
 */
final class HostedRobot extends Simple implements SocSmall {
    /** Range of the kin sensor by default: more than the field's diagonal. */
    private static final double DEFAULT_KIN_RANGE = 4.0;
    private static final Vec2[] NONE = new Vec2[0];

    private final int id;
    private final Side side;
    private final FieldView view;
    private final TeamMessages messages;
    private final int tickMs;

    private double desiredHeading;
    private double speed;
    private double baseSpeed = MAX_TRANSLATION;
    private boolean kick;
    private String display = "blank";
    private double kinRange = DEFAULT_KIN_RANGE;
    private double obstacleRange = DEFAULT_KIN_RANGE;
    private TBDictionary dictionary = new TBDictionary();

    private final KinReading teammates = new KinReading();
    private final KinReading opponents = new KinReading();
    private final KinReading obstacles = new KinReading();
    private long scoredStamp;
    private int justScored;

    HostedRobot(int id, FieldView view, TeamMessages messages, int tickMs) {
        this.id = id;
        this.side = ObjectIds.sideOf(id);
        this.view = view;
        this.messages = messages;
        this.tickMs = tickMs;
    }

    /** A reading cached by timestamp, as in TeamBots 2.0e: a newer stamp refreshes it, −1 reads fresh, stamp kept. */
    private static final class KinReading {
        long stamp;
        Vec2[] value = NONE;

        boolean refresh(long ts) {
            if (ts == -1) {
                return true;
            }
            if (ts > stamp) {
                stamp = ts;
                return true;
            }
            return false;
        }
    }

    /** Starts a step: a kick lasts one step, the rest persists. */
    void beginStep() {
        kick = false;
    }

    /** What the simulator does with this robot in the tick. */
    RobotCommand command() {
        return new RobotCommand(desiredHeading, speed * baseSpeed / MAX_TRANSLATION, kick);
    }

    String displayString() {
        return display;
    }

    int id() {
        return id;
    }

    // SimpleInterface

    @Override
    public long getTime() {
        return view.tick * tickMs;
    }

    @Override
    public Vec2 getPosition(long timestamp) {
        return new Vec2(view.x[id], view.y[id]);
    }

    @Override
    public double getSteerHeading(long timestamp) {
        return view.heading[id];
    }

    @Override
    public void setSteerHeading(long timestamp, double heading) {
        if (Double.isFinite(heading)) {
            desiredHeading = Units.ClipRad(heading);
        }
    }

    @Override
    public void setSpeed(long timestamp, double s) {
        speed = s > 0 ? Math.min(s, 1) : 0;
    }

    @Override
    public void setBaseSpeed(double s) {
        baseSpeed = s > 0 ? Math.min(s, MAX_TRANSLATION) : 0;
    }

    @Override
    public void setDisplayString(String s) {
        display = s;
    }

    @Override
    public int getID() {
        return id;
    }

    @Override
    public int getID(long timestamp) {
        return id;
    }

    @Override
    public void setID(int newId) {
        // the simulator numbers its objects; a team cannot renumber a robot
    }

    @Override
    public Vec2[] getObstacles(long timestamp) {
        if (obstacles.refresh(timestamp)) {
            obstacles.value = rims(ObjectIds.WEST_FIRST, ObjectIds.EAST_LAST, obstacleRange);
        }
        return obstacles.value;
    }

    @Override
    public void setObstacleMaxRange(double range) {
        obstacleRange = range;
    }

    @Override
    public void resetPosition(Vec2 position) {
        // the simulator places robots (kick-off); ignored
    }

    @Override
    public void resetSteerHeading(double heading) {
        // the simulator places robots (kick-off); ignored
    }

    @Override
    public TBDictionary getDictionary() {
        return dictionary;
    }

    @Override
    public void setDictionary(TBDictionary d) {
        dictionary = d;
    }

    @Override
    public Color getForegroundColor() {
        return side == Side.WEST ? Color.WHITE : Color.BLACK;
    }

    @Override
    public Color getBackgroundColor() {
        return side == Side.WEST ? Color.BLUE : Color.RED;
    }

    @Override
    public void quit() {
    }

    // KinSensor

    @Override
    public Vec2[] getTeammates(long timestamp) {
        if (teammates.refresh(timestamp)) {
            int first = ObjectIds.firstId(side);
            teammates.value = rims(first, first + ObjectIds.TEAM_SIZE - 1, kinRange);
        }
        Vec2[] copy = new Vec2[teammates.value.length];
        for (int i = 0; i < copy.length; i++) {
            copy[i] = new Vec2(teammates.value[i]);
        }
        return copy;
    }

    @Override
    public Vec2[] getOpponents(long timestamp) {
        if (opponents.refresh(timestamp)) {
            int first = ObjectIds.firstId(side.other());
            opponents.value = rims(first, first + ObjectIds.TEAM_SIZE - 1, kinRange);
        }
        return opponents.value;
    }

    /** Vectors to the near rim of every other robot with an id in [from, to] within range, ascending id. */
    private Vec2[] rims(int from, int to, double range) {
        Vec2[] out = new Vec2[to - from + (id >= from && id <= to ? 0 : 1)];
        int n = 0;
        for (int other = from; other <= to; other++) {
            if (other == id) {
                continue;
            }
            Vec2 v = new Vec2(view.x[other] - view.x[id], view.y[other] - view.y[id]);
            if (v.r - RADIUS > range) {
                continue;
            }
            v.setr(Math.max(0, v.r - RADIUS));
            out[n++] = v;
        }
        return n == out.length ? out : java.util.Arrays.copyOf(out, n);
    }

    @Override
    public int getPlayerNumber(long timestamp) {
        return ObjectIds.playerNumber(id);
    }

    @Override
    public void setKinMaxRange(double range) {
        kinRange = range;
    }

    // KickActuator

    @Override
    public boolean canKick(long timestamp) {
        double h = view.heading[id];
        double spotX = view.x[id] + RADIUS * StrictMath.cos(h);
        double spotY = view.y[id] + RADIUS * StrictMath.sin(h);
        double dx = view.ballX() - spotX;
        double dy = view.ballY() - spotY;
        return Math.sqrt(dx * dx + dy * dy) <= KICKER_SPOT_RADIUS;
    }

    @Override
    public void kick(long timestamp) {
        kick = true;
    }

    // GoalSensor

    @Override
    public Vec2 getOurGoal(long timestamp) {
        return toGoal(side);
    }

    @Override
    public Vec2 getOpponentsGoal(long timestamp) {
        return toGoal(side.other());
    }

    /** The vector to the middle of the goal {@code defender} defends (west's at x = −1.37). */
    private Vec2 toGoal(Side defender) {
        double goalX = defender == Side.WEST ? -Field.HALF_LENGTH : Field.HALF_LENGTH;
        return new Vec2(goalX - view.x[id], -view.y[id]);
    }

    // BallSensor

    @Override
    public Vec2 getBall(long timestamp) {
        return new Vec2(view.ballX() - view.x[id], view.ballY() - view.y[id]);
    }

    @Override
    public int getJustScored(long timestamp) {
        if (timestamp == -1 || timestamp > scoredStamp) {
            if (timestamp != -1) {
                scoredStamp = timestamp;
            }
            int ours = side == Side.WEST ? view.scoreWest - view.lastWest : view.scoreEast - view.lastEast;
            int theirs = side == Side.WEST ? view.scoreEast - view.lastEast : view.scoreWest - view.lastWest;
            justScored = ours > 0 ? 1 : theirs > 0 ? -1 : 0;
        }
        return justScored;
    }

    // Transceiver

    @Override
    public void broadcast(Message m) {
        messages.broadcast(ObjectIds.playerNumber(id), m);
    }

    @Override
    public void unicast(int player, Message m) throws CommunicationException {
        messages.unicast(player, m);
    }

    @Override
    public void multicast(int[] players, Message m) throws CommunicationException {
        for (int p : players) {
            messages.unicast(p, m);
        }
    }

    @Override
    public CircularBufferEnumeration getReceiveChannel() {
        return messages.inbox(ObjectIds.playerNumber(id)).elements();
    }

    @Override
    public void setCommunicationMaxRange(double range) {
        // no range limit applies (as in TeamBots)
    }

    @Override
    public boolean connected() {
        return true;
    }
}
