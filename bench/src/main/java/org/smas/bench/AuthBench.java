package org.smas.bench;

import java.util.Collection;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.RunnerException;
import org.smas.bench.auth.ActionAuthBenchmark;
import org.smas.bench.auth.FrameAuthBenchmark;

/**
 * {@code smas bench auth [--quick]}: JMH figures for the cost of authenticated actions under a team secret —
 * signing at the RCS, verifying at the simulator — and of authenticated frames — signing once per frame at the
 * simulator, verifying at each subscriber — next to the codec cost every message has.
 */
public final class AuthBench {
    private AuthBench() {
    }

    public static void main(String[] args) throws RunnerException {
        Collection<RunResult> results = JmhRun.run("auth", "JMH: ns to sign and verify one robot action (HMAC-SHA256)",
                ActionAuthBenchmark.class, args);
        if (results == null) {
            return;
        }
        String[] texts = ActionAuthBenchmark.sampleTexts();
        System.out.println();
        System.out.printf("Action without a secret (%d characters): %s%n", texts[0].length(), texts[0]);
        System.out.printf("Action with a secret    (%d characters): %s%n", texts[1].length(), texts[1]);
        for (RunResult r : results) {
            String name = r.getParams().getBenchmark();
            System.out.printf("  %-14s %8.1f ns/action  (±%.1f)%n", name.substring(name.lastIndexOf('.') + 1),
                    r.getPrimaryResult().getScore(), r.getPrimaryResult().getScoreError());
        }
        double[] cpu = ActionAuthBenchmark.cpuNanosPerAction(JmhRun.isQuick(args) ? 5 : 10, 50_000);
        System.out.printf("Thread CPU time (best of the rounds; unaffected by other processes' load):%n");
        System.out.printf("  %-14s %8.1f ns/action%n  %-14s %8.1f ns/action%n  %-14s %8.1f ns/action%n", "sign", cpu[0],
                "verify", cpu[1], "codec", cpu[2]);
        frames(args);
    }

    /** The same for vision frames: signed once per frame at the simulator, verified at every subscriber. */
    private static void frames(String[] args) throws RunnerException {
        Collection<RunResult> results = JmhRun.run("auth", "JMH: ns to sign and verify one vision frame (HMAC-SHA256)",
                FrameAuthBenchmark.class, args);
        if (results == null) {
            return;
        }
        String[] texts = FrameAuthBenchmark.sampleTexts();
        System.out.println();
        System.out.printf("Frame without a secret: %d characters; with a secret: %d (…%s)%n", texts[0].length(),
                texts[1].length(), texts[1].substring(texts[0].length()));
        for (RunResult r : results) {
            String name = r.getParams().getBenchmark();
            System.out.printf("  %-14s %8.1f ns/frame  (±%.1f)%n", name.substring(name.lastIndexOf('.') + 1),
                    r.getPrimaryResult().getScore(), r.getPrimaryResult().getScoreError());
        }
        double[] cpu = FrameAuthBenchmark.cpuNanosPerFrame(JmhRun.isQuick(args) ? 5 : 10, 20_000);
        System.out.printf("Thread CPU time (best of the rounds):%n");
        System.out.printf("  %-34s %8.1f ns/frame (once, for all subscribers)%n", "sign (simulator)", cpu[0]);
        System.out.printf("  %-34s %8.1f ns/frame (at each subscriber)%n", "verify over the received bytes", cpu[1]);
        System.out.printf("  %-34s %8.1f ns/frame (the way before)%n", "verify re-encoding the frame", cpu[2]);
        System.out.printf("  %-34s %8.1f ns/frame%n", "codec encode + decode", cpu[3]);
        System.out.printf("Per tick with N subscribers: sign + N x verify, e.g. N = 6 (coach, five RCSs): %.1f ns%n",
                cpu[0] + 6 * cpu[1]);
    }
}
