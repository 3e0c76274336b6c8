package EDU.gatech.cc.is.abstractrobot;

/** The generic robot a control system is handed in {@code init}; the simulator's robots extend it. */
public abstract class Simple implements SimpleInterface {
    protected Simple() {
    }
}
