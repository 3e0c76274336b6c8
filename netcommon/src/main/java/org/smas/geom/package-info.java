/** Field geometry ({@link org.smas.geom.Field}), {@link org.smas.geom.Vec2} and angle arithmetic. */
package org.smas.geom;
