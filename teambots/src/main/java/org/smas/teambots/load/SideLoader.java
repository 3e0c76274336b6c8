package org.smas.teambots.load;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;

/**
 * The class loader of one side's team. It sees the team path, the TeamBots API and the JDK, nothing of SMAS.
 * It defines itself, rewritten ({@link TeamRewriter}): the team's classes, the Clay nodes (team-side library
 * code: their diagnostics reach the team's console) and its own {@link TeamRuntime}. The rest of the API (robot
 * interfaces, {@code Vec2}, {@code Units}: no state) is the simulator's, shared by both sides so that the host
 * and the team agree on the types.
 */
public final class SideLoader extends ClassLoader {
    /** Packages of the API; a team's copy of them is never used. */
    static final String API_PREFIX = "EDU/";
    private static final String CLAY_PREFIX = "EDU/gatech/cc/is/clay/";
    private static final String RUNTIME = TeamRuntime.class.getName().replace('.', '/');
    private static final ClassLoader HOST = SideLoader.class.getClassLoader();

    static {
        registerAsParallelCapable();
    }

    private final TeamPath path;

    public SideLoader(TeamPath path, String name) {
        super(name, ClassLoader.getPlatformClassLoader());
        this.path = path;
    }

    @Override
    protected Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
        synchronized (getClassLoadingLock(name)) {
            Class<?> c = findLoadedClass(name);
            if (c == null) {
                String internal = name.replace('.', '/');
                if (internal.startsWith(API_PREFIX) && !internal.startsWith(CLAY_PREFIX)) {
                    c = HOST.loadClass(name);
                } else if (isJdk(internal)) {
                    c = getParent().loadClass(name);
                } else {
                    byte[] own = ownBytes(internal);
                    if (own != null) {
                        byte[] b = TeamRewriter.rewrite(own);
                        c = defineClass(name, b, 0, b.length);
                    } else {
                        c = getParent().loadClass(name);
                    }
                }
            }
            if (resolve) {
                resolveClass(c);
            }
            return c;
        }
    }

    /** The class file this loader defines itself for {@code internal}, or {@code null}. */
    private byte[] ownBytes(String internal) {
        if (internal.equals(RUNTIME) || internal.startsWith(CLAY_PREFIX)) {
            return hostBytes(internal);
        }
        if (internal.startsWith(API_PREFIX)) {
            return null;
        }
        return path.classBytes(internal);
    }

    /**
     * The class file a name resolves to from this loader, as the linkage check reads it: the team path, the API
     * or the JDK; {@code null} when no one provides it.
     */
    byte[] classBytes(String internal) {
        if (internal.equals(RUNTIME) || internal.startsWith(API_PREFIX)) {
            return hostBytes(internal);
        }
        if (isJdk(internal)) {
            return read(ClassLoader.getPlatformClassLoader(), internal);
        }
        return path.classBytes(internal);
    }

    /** Whether {@code internal} is one of the team's own classes. */
    boolean isTeamClass(String internal) {
        return !internal.startsWith(API_PREFIX) && !internal.equals(RUNTIME) && !isJdk(internal)
                && path.classBytes(internal) != null;
    }

    private static boolean isJdk(String internal) {
        return internal.startsWith("java/") || internal.startsWith("javax/") || internal.startsWith("jdk/");
    }

    private static byte[] hostBytes(String internal) {
        return read(HOST, internal);
    }

    private static byte[] read(ClassLoader loader, String internal) {
        try (InputStream in = loader.getResourceAsStream(internal + ".class")) {
            return in == null ? null : in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read class " + internal, e);
        }
    }
}
