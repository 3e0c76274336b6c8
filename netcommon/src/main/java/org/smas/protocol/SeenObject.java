package org.smas.protocol;

/** One {@code ID id flag x y heading} piece of a vision frame: an object as the camera sees it. */
public record SeenObject(int id, int flag, double x, double y, double heading) {
}
