/**
 * The vision system: {@link org.smas.vision.VisionSystem}, hosted by the simulator, sends every frame to its
 * subscribers over UDP; {@link org.smas.vision.VisionClient} is the subscriber's side (coach, RCS).
 */
package org.smas.vision;
