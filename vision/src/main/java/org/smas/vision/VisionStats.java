package org.smas.vision;

import org.smas.transport.TransportStats;

/**
 * Counters of a {@link VisionSystem}.
 *
 * @param framesPublished  frames given to {@link VisionSystem#publish}
 * @param datagramsSent    datagrams queued (one per subscriber and frame, plus the extra target)
 * @param sendFailures     datagrams refused (full queue) or failed
 * @param subscriptions    subscription messages received (new and renewals)
 * @param unsubscriptions  unsubscribe messages received
 * @param expired          subscribers forgotten for not renewing
 * @param refused          new subscribers refused because the table was full
 * @param ignored          other messages received and not handled
 * @param transport        the socket's own counters (drops by cause)
 */
public record VisionStats(long framesPublished, long datagramsSent, long sendFailures, long subscriptions,
                          long unsubscriptions, long expired, long refused, long ignored, TransportStats transport) {
}
