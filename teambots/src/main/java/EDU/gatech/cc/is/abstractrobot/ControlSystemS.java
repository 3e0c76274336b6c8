package EDU.gatech.cc.is.abstractrobot;

/**
 * A robot's control system. The runner calls the lower-case lifecycle methods; by default they call the
 * capitalised ones that most teams override, as in TeamBots 2.0e: {@code configure()} once, then
 * {@code trialInit()}, {@code takeStep()} every step, {@code trialEnd()} and {@code quit()} at the end.
 */
public class ControlSystemS {
    public static final int CSSTAT_OK = 0;
    public static final int CSSTAT_ERROR = 1;
    public static final int CSSTAT_DONE = 2;

    public Simple abstract_robot;
    public long seed;

    public ControlSystemS() {
    }

    /** The runner hands over the robot and a seed. */
    public void init(Simple robot, long seed) {
        this.abstract_robot = robot;
        this.seed = seed;
    }

    /** Deprecated form of {@link #init}. */
    public void Init(Simple robot) {
        init(robot, seed);
    }

    public void configure() {
        Configure();
    }

    public void Configure() {
    }

    public int takeStep() {
        return TakeStep();
    }

    public int TakeStep() {
        return CSSTAT_OK;
    }

    public void trialInit() {
    }

    public void trialEnd() {
    }

    public void TrialInit() {
    }

    public void TrialEnd() {
    }

    public void quit() {
    }

    public Simple getAbstractRobot() {
        return abstract_robot;
    }
}
