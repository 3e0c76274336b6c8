package org.smas.coach.instructions;

import java.io.IOException;
import java.net.InetSocketAddress;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.CopySigner;
import org.smas.auth.Session;
import org.smas.auth.TeamSecret;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.Endpoint;
import org.smas.protocol.InstructionCopy;
import org.smas.transport.UdpTransport;

/**
 * Sends the simulator a copy of every instruction the coach decides on a frame ({@code IC}, docs/PROTOCOL.md
 * 3.10), as a datagram to its action port (the endpoint the permits name), so that the match record and the
 * control panel show the coach's plan. Under a team secret each copy is signed with the coach key of this coach's
 * epoch (docs/SECURITY.md). Sending never blocks; a failed send is counted by the transport.
 */
public final class InstructionCopies implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(InstructionCopies.class);

    private final UdpTransport socket;
    private final InetSocketAddress simulator;
    private final CopySigner signer;

    private InstructionCopies(UdpTransport socket, InetSocketAddress simulator, CopySigner signer) {
        this.socket = socket;
        this.simulator = simulator;
        this.signer = signer;
    }

    /**
     * A send-only socket towards {@code sim}.
     *
     * @param epoch this coach's epoch (its start in wall-clock ms: a restarted coach has a larger one)
     */
    public static InstructionCopies open(Endpoint sim, TeamSecret secret, long epoch) throws IOException {
        InetSocketAddress to = new InetSocketAddress(sim.host(), sim.port());
        if (to.isUnresolved()) {
            throw new IOException("simulator host " + sim.host() + " cannot be resolved");
        }
        UdpTransport socket = UdpTransport.bind(null, 0, null);
        LOG.info("copies of the instructions go to the simulator at {} ({})", sim,
                secret == null ? "unsigned: no team secret" : "signed with the coach key of epoch " + epoch);
        return new InstructionCopies(socket, to, secret == null ? null : new CopySigner(secret, epoch));
    }

    /** Copies an instruction that answers a frame (one without a frame tag has nothing to be recorded with). */
    public void send(CoachInstruction instruction) {
        if (instruction.frameTag() < 0) {
            return;
        }
        InstructionCopy copy = new InstructionCopy(instruction);
        socket.send(signer == null ? copy : signer.sign(copy), simulator);
    }

    /** Signs for a new simulator session from now on (team secret; nothing without one). */
    public void useSession(Session s) {
        if (signer != null) {
            signer.useSession(s);
        }
    }

    @Override
    public void close() {
        socket.close();
    }
}
