/**
 * The SMAS wire protocol as typed values: one record per message ({@link org.smas.protocol.Message} and its
 * implementations), the code tables ({@link org.smas.protocol.Channel}, {@link org.smas.protocol.ObjectIds},
 * {@link org.smas.protocol.Strategy}, {@link org.smas.protocol.ActionOp}, …) and the text codec
 * {@link org.smas.protocol.ProtocolCodec}. docs/PROTOCOL.md is the reference of the format.
 */
package org.smas.protocol;
