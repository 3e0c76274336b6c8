package org.smas.tests.lan;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/**
 * A small LAN of network namespaces made for one test: a bridge in its own namespace and one namespace per
 * "host", each joined to the bridge by a veth pair and given an address of {@value #SUBNET}.0/24 that exists only
 * inside these namespaces. Nothing is routed out of them: no host has a default route, and the root namespace
 * gets no interface. {@link #close()} deletes every namespace it made (their interfaces go with them); a shutdown
 * hook does the same if the JVM ends first.
 */
final class NetNamespaces implements AutoCloseable {
    static final String SUBNET = "10.203.0";
    /** Name of each host's LAN interface. */
    static final String NIC = "eth0";

    private final String prefix;
    private final String bridge;
    private final Map<String, String> hosts = new LinkedHashMap<>();
    private final List<String> made = new ArrayList<>();
    private final Thread hook = new Thread(this::deleteAll, "netns-cleanup");

    private NetNamespaces(String prefix) {
        this.prefix = prefix;
        this.bridge = prefix + "br";
        Runtime.getRuntime().addShutdownHook(hook);
    }

    /**
     * Why namespaces cannot be made here, or {@code null} when they can (root, iproute2, {@code ip netns add} works).
     */
    static String unavailable() {
        try {
            Result id = run(List.of("id", "-u"));
            if (id.code != 0 || !id.out.strip().equals("0")) {
                return "needs root to create network namespaces (uid " + id.out.strip() + ")";
            }
            String probe = "smasprobe" + ProcessHandle.current().pid();
            Result add = run(List.of("ip", "netns", "add", probe));
            if (add.code != 0) {
                return "'ip netns add' failed: " + add.out.strip();
            }
            run(List.of("ip", "netns", "del", probe));
            return null;
        } catch (IOException e) {
            return "iproute2 ('ip') is not available: " + e.getMessage();
        }
    }

    /** A bridge namespace and one namespace per host; host {@code i} of {@code names} gets address {@code octets[i]}. */
    static NetNamespaces create(Map<String, Integer> hostOctets) throws IOException {
        deleteStale();
        NetNamespaces n = new NetNamespaces("smas" + ProcessHandle.current().pid() + "-");
        try {
            n.ns(n.bridge);
            n.ip(n.bridge, "link", "add", "br0", "type", "bridge", "mcast_snooping", "0");
            n.ip(n.bridge, "link", "set", "br0", "up");
            n.ip(n.bridge, "link", "set", "lo", "up");
            int k = 0;
            for (Map.Entry<String, Integer> h : hostOctets.entrySet()) {
                String name = n.prefix + h.getKey();
                n.ns(name);
                String port = "vb" + k++;
                n.ip(n.bridge, "link", "add", port, "type", "veth", "peer", "name", NIC, "netns", name);
                n.ip(n.bridge, "link", "set", port, "master", "br0", "up");
                String address = SUBNET + "." + h.getValue();
                n.ip(name, "addr", "add", address + "/24", "dev", NIC);
                n.ip(name, "link", "set", NIC, "up");
                n.ip(name, "link", "set", "lo", "up");
                // multicast leaves by the LAN interface (there is no default route)
                n.ip(name, "route", "add", "224.0.0.0/4", "dev", NIC);
                n.hosts.put(h.getKey(), address);
            }
        } catch (IOException | RuntimeException e) {
            n.close();
            throw e;
        }
        return n;
    }

    /** Deletes the namespaces of earlier runs whose JVM is gone without cleaning up (killed). */
    private static void deleteStale() throws IOException {
        java.util.regex.Pattern ours = java.util.regex.Pattern.compile("^smas(\\d+)-\\S+");
        for (String line : run(List.of("ip", "netns", "list")).out.split("\n")) {
            java.util.regex.Matcher m = ours.matcher(line.strip());
            if (m.find() && ProcessHandle.of(Long.parseLong(m.group(1))).map(h -> !h.isAlive()).orElse(true)) {
                run(List.of("ip", "netns", "del", m.group(0)));
            }
        }
    }

    /** The host's address on the LAN. */
    String address(String host) {
        return hosts.get(host);
    }

    /** {@code command} to run inside the host's namespace. */
    List<String> exec(String host, List<String> command) {
        List<String> cmd = new ArrayList<>(List.of("ip", "netns", "exec", prefix + host));
        cmd.addAll(command);
        return cmd;
    }

    /**
     * On {@code host}, rewrites the source of every UDP datagram sent from local port {@code port} to
     * {@code address:toPort} (an nftables source NAT rule): what a raw socket forging that source would send.
     * Needs nftables ({@code nft}).
     */
    void spoofSource(String host, int port, String address, int toPort) throws IOException {
        String ns = prefix + host;
        check(run(List.of("ip", "netns", "exec", ns, "nft", "add", "table", "ip", "smas_spoof")),
                "nft add table (is nftables installed?)");
        check(run(List.of("ip", "netns", "exec", ns, "nft", "add", "chain", "ip", "smas_spoof", "post",
                "{ type nat hook postrouting priority 100 ; }")), "nft add chain");
        check(run(List.of("ip", "netns", "exec", ns, "nft", "add", "rule", "ip", "smas_spoof", "post", "udp", "sport",
                Integer.toString(port), "snat", "to", address + ":" + toPort)), "nft add rule");
    }

    private void ns(String name) throws IOException {
        check(run(List.of("ip", "netns", "add", name)), "ip netns add " + name);
        made.add(name);
    }

    private void ip(String ns, String... args) throws IOException {
        List<String> cmd = new ArrayList<>(List.of("ip", "-n", ns));
        cmd.addAll(List.of(args));
        check(run(cmd), String.join(" ", cmd));
    }

    private static void check(Result r, String what) throws IOException {
        if (r.code != 0) {
            throw new IOException(what + " failed (" + r.code + "): " + r.out.strip());
        }
    }

    private record Result(int code, String out) {
    }

    private static Result run(List<String> cmd) throws IOException {
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        try {
            if (!p.waitFor(20, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new IOException(String.join(" ", cmd) + " did not finish");
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted", e);
        }
        return new Result(p.exitValue(), new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8));
    }

    private synchronized void deleteAll() {
        for (int i = made.size() - 1; i >= 0; i--) {
            try {
                run(List.of("ip", "netns", "del", made.get(i)));
            } catch (IOException e) {
                // best effort; the next run's names differ
            }
        }
        made.clear();
    }

    /** Deletes every namespace made (their veth pairs and the bridge go with them). */
    @Override
    public void close() {
        deleteAll();
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException e) {
            // shutting down already
        }
    }
}
