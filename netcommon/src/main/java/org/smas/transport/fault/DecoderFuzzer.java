package org.smas.transport.fault;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;

/**
 * Throws random and mutated inputs at {@link ProtocolCodec#decode} (text and bytes) and checks that each one
 * is either decoded — and then survives an encode/decode round trip — or refused with a
 * {@link ProtocolException}. Anything else (another exception, an error, a round trip that changes the
 * message) is a finding.
 *
 * <p>{@code java -cp sim/target/smas-sim.jar org.smas.transport.fault.DecoderFuzzer [COUNT] [SEED] [THREADS]}
 * (the {@code scripts/fuzz} script); exits 1 when there was any finding. Threads share the count, each with
 * its own seed derived from SEED, so a run is reproducible for a given thread count.
 */
public final class DecoderFuzzer {
    /** Characters the protocol uses, so random texts get past the first checks more often. */
    private static final String ALPHABET = "CHTAGSCRIDGMTKFRPQNMSECPGPDVSSIMSUBHBDTPS0123456789 ;.-+eE\t:";
    private static final String[] SEEDS = {
        "CH 1;TAG 1;SCR 0 0;ID 5 3 0.0 0.0 0.0;ID 6 1 -1.2 0.0 0.0;ID 7 1 0.5 -0.25  0.18556932891554936;"
                + "ID 11 2 -0.7041717163715389 0.19831275890417688 3.525927365518515;",
        "CH 1;TAG 1200;SCR 1 0;GM 1;TK 1200 1765540000123456 0;ID 5 3 0.3 -0.1 0.0;ID 6 1 -1.25 0.0 0.0;",
        "CH 1;TAG 7;GM 3;",
        "CH 2;TAG 4;GS 5 7;ID 9 3 7;ID 7 5 9;",
        "CH 2;TAG 900;FR 1200;",
        "CH 2;TAG 123;ID 7 0 0;",
        "CH 2;TAG 17;PG 8 1 1;VS 192.168.1.10 40001;SIM 192.168.1.10 40002;",
        "CH 2;TAG 19;PD 1 all five robot ids are held;",
        "CH 2;TAG 1;SUB 50124;",
        "CH 7;TAG 4;ID 9 0.5477148459690647 1.0 10",
        "CH 7;TAG 1201;ID 9 -0.31 0.8 11;DT 2140;PS 7;",
        "CH 7;TAG 123;ID 6 2;",
        "CH 7;TAG 1;HB;",
        "CH 7;TAG 1;PQ 0;NM lab-pc-3;SEC s3cret;",
        "CH 7;TAG 2;SUB 50123 8;",
    };

    private final ProtocolCodec codec = new ProtocolCodec();
    private final SplittableRandom random;
    private final List<String> findings = new ArrayList<>();
    private long decoded;
    private long refused;
    private long unexpected;

    /** The outcome of a run. */
    public record Result(long inputs, long decoded, long refused, long unexpected, List<String> findings) {
    }

    public DecoderFuzzer(long seed) {
        this.random = new SplittableRandom(seed);
    }

    public static void main(String[] args) {
        long count = args.length > 0 ? parseCount(args[0]) : 1_000_000;
        long seed = args.length > 1 ? Long.parseLong(args[1]) : 1;
        int threads = args.length > 2 ? Integer.parseInt(args[2])
                : Math.max(1, Runtime.getRuntime().availableProcessors());
        long t0 = System.nanoTime();
        Result r = runParallel(count, seed, threads);
        double s = (System.nanoTime() - t0) / 1e9;
        System.out.printf(Locale.ROOT, "fuzz: %d inputs (seed %d, %d threads) in %.1f s: %d decoded, %d refused with a"
                + " protocol error, %d unexpected%n", r.inputs(), seed, threads, s, r.decoded(), r.refused(),
                r.unexpected());
        for (String f : r.findings()) {
            System.out.println("  " + f);
        }
        System.exit(r.unexpected() == 0 ? 0 : 1);
    }

    /** Splits {@code count} over {@code threads} fuzzers (seeds derived from {@code seed}) and adds up. */
    public static Result runParallel(long count, long seed, int threads) {
        Result[] parts = new Result[threads];
        Thread[] workers = new Thread[threads];
        for (int t = 0; t < threads; t++) {
            int k = t;
            long share = count / threads + (t < count % threads ? 1 : 0);
            workers[t] = new Thread(() -> parts[k] = new DecoderFuzzer(FaultSpec.streamSeed(seed, "fuzz-" + k))
                    .run(share), "fuzz-" + t);
            workers[t].start();
        }
        long decoded = 0;
        long refused = 0;
        long unexpected = 0;
        List<String> findings = new ArrayList<>();
        for (int t = 0; t < threads; t++) {
            try {
                workers[t].join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("fuzzing interrupted", e);
            }
            decoded += parts[t].decoded();
            refused += parts[t].refused();
            unexpected += parts[t].unexpected();
            findings.addAll(parts[t].findings());
        }
        return new Result(count, decoded, refused, unexpected, findings);
    }

    private static long parseCount(String s) {
        String t = s.replace("_", "").toLowerCase(Locale.ROOT);
        if (t.contains("e")) {
            return (long) Double.parseDouble(t);
        }
        return Long.parseLong(t);
    }

    /** Runs {@code count} inputs: a quarter random, three quarters mutated protocol texts. */
    public Result run(long count) {
        for (long i = 0; i < count; i++) {
            int kind = (int) (i & 7);
            switch (kind) {
                case 0 -> checkBytes(randomBytes());
                case 1 -> check(randomText(ALPHABET));
                default -> {
                    String m = mutate(pick());
                    if ((i & 8) == 0) {
                        check(m);
                    } else {
                        checkBytes(m.getBytes(StandardCharsets.ISO_8859_1));
                    }
                }
            }
        }
        return new Result(count, decoded, refused, unexpected, List.copyOf(findings));
    }

    private String pick() {
        return SEEDS[random.nextInt(SEEDS.length)];
    }

    private void check(String text) {
        try {
            Message m = codec.decode(text);
            decoded++;
            roundTrip(m, text);
        } catch (ProtocolException e) {
            refused++;
        } catch (Throwable t) {
            finding(text, t);
        }
    }

    private void checkBytes(byte[] bytes) {
        try {
            Message m = codec.decode(bytes, 0, bytes.length);
            decoded++;
            roundTrip(m, new String(bytes, StandardCharsets.ISO_8859_1));
        } catch (ProtocolException e) {
            refused++;
        } catch (Throwable t) {
            finding(new String(bytes, StandardCharsets.ISO_8859_1), t);
        }
    }

    private void roundTrip(Message m, String input) throws ProtocolException {
        Message again = codec.decode(codec.encode(m));
        if (!again.equals(m)) {
            finding(input, new IllegalStateException("round trip changed the message: " + m + " -> " + again));
        }
    }

    private void finding(String input, Throwable t) {
        unexpected++;
        if (findings.size() < 20) {
            String shown = input.length() > 120 ? input.substring(0, 120) + "..." : input;
            findings.add(t + " on " + shown.replace("\n", "\\n").replace("\r", "\\r"));
        }
    }

    private byte[] randomBytes() {
        byte[] b = new byte[random.nextInt(0, 300)];
        for (int i = 0; i < b.length; i++) {
            b[i] = (byte) random.nextInt(256);
        }
        return b;
    }

    private String randomText(String alphabet) {
        int n = random.nextInt(0, 200);
        StringBuilder sb = new StringBuilder(n);
        for (int i = 0; i < n; i++) {
            sb.append(alphabet.charAt(random.nextInt(alphabet.length())));
        }
        return sb.toString();
    }

    /** One to four edits of a valid text: the ways a datagram or a line gets damaged or forged. */
    private String mutate(String valid) {
        StringBuilder sb = new StringBuilder(valid);
        int edits = 1 + random.nextInt(4);
        for (int e = 0; e < edits; e++) {
            int at = sb.length() == 0 ? 0 : random.nextInt(sb.length());
            switch (random.nextInt(20)) {
                case 0 -> { // replace a character by anything
                    if (sb.length() > 0) {
                        sb.setCharAt(at, (char) random.nextInt(256));
                    }
                }
                case 1 -> sb.insert(at, ALPHABET.charAt(random.nextInt(ALPHABET.length())));
                case 2 -> { // delete a stretch
                    int end = Math.min(sb.length(), at + 1 + random.nextInt(8));
                    sb.delete(at, end);
                }
                case 3 -> sb.setLength(at); // truncated
                case 4 -> sb.insert(at, extremeNumber());
                case 5 -> { // repeat a piece
                    int semi = sb.indexOf(";", at);
                    int start = sb.lastIndexOf(";", at) + 1;
                    if (semi > start) {
                        sb.insert(semi + 1, sb.substring(start, semi + 1));
                    }
                }
                case 6 -> sb.insert(at, ";;");
                case 7 -> sb.insert(at, "ZZ " + random.nextInt() + ";");
                case 8 -> { // a digit changed
                    if (sb.length() > 0 && Character.isDigit(sb.charAt(at))) {
                        sb.setCharAt(at, (char) ('0' + random.nextInt(10)));
                    } else {
                        sb.insert(at, (char) ('0' + random.nextInt(10)));
                    }
                }
                case 9 -> sb.append(" 9".repeat(random.nextInt(1, 3000))); // very long input
                default -> { // swap two pieces
                    int a = sb.indexOf(";");
                    int b = a < 0 ? -1 : sb.indexOf(";", a + 1);
                    if (b > a + 1) {
                        String first = sb.substring(0, a + 1);
                        String second = sb.substring(a + 1, b + 1);
                        sb.replace(0, b + 1, second + first);
                    }
                }
            }
        }
        return sb.toString();
    }

    private String extremeNumber() {
        return switch (random.nextInt(9)) {
            case 0 -> "99999999999999999999999";
            case 1 -> "-9223372036854775809";
            case 2 -> "1e400";
            case 3 -> "NaN";
            case 4 -> "Infinity";
            case 5 -> "0x1F";
            case 6 -> "1.7976931348623157E309";
            case 7 -> "-0.0";
            default -> "4.9e-325";
        };
    }
}
