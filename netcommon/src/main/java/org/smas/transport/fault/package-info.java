/**
 * Fault injection for tests and the launcher ({@code --faults loss=0.2,delay=5ms,jitter=3ms,dup=0.01,reorder=0.01}):
 * a parsed {@link org.smas.transport.fault.FaultSpec}, the seeded {@link org.smas.transport.fault.FaultInjector}
 * that decides each message's fate and schedules delays on an event loop, and adapters for UDP sending
 * ({@link org.smas.transport.fault.FaultyUdpSender}), UDP receiving
 * ({@link org.smas.transport.fault.FaultyMessageHandler}) and TCP writing
 * ({@link org.smas.transport.fault.FaultyConnection}), and the pipeline handler behind the transports'
 * {@code faults} option ({@link org.smas.transport.fault.FaultInjectionHandler}). Also the protocol decoders' fuzzer
 * ({@link org.smas.transport.fault.DecoderFuzzer}).
 */
package org.smas.transport.fault;
