package org.smas.teambots.load;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.objectweb.asm.ClassWriter;
import org.objectweb.asm.MethodVisitor;
import org.objectweb.asm.Opcodes;

/** The load-time rewrites reach the side's own runtime: seeded randomness, per loader. */
class TeamRewriterTest {

    @TempDir
    Path dir;

    /** A 45.3 class: {@code static long draw()} = {@code new Random().nextLong() + (long) (Math.random() * 1e9)}. */
    private void writeDrawer() throws Exception {
        ClassWriter cw = new ClassWriter(ClassWriter.COMPUTE_MAXS);
        cw.visit(Opcodes.V1_1, Opcodes.ACC_PUBLIC | Opcodes.ACC_SUPER, "Drawer", null, "java/lang/Object", null);
        MethodVisitor m = cw.visitMethod(Opcodes.ACC_PUBLIC | Opcodes.ACC_STATIC, "draw", "()J", null, null);
        m.visitCode();
        m.visitTypeInsn(Opcodes.NEW, "java/util/Random");
        m.visitInsn(Opcodes.DUP);
        m.visitMethodInsn(Opcodes.INVOKESPECIAL, "java/util/Random", "<init>", "()V", false);
        m.visitMethodInsn(Opcodes.INVOKEVIRTUAL, "java/util/Random", "nextLong", "()J", false);
        m.visitMethodInsn(Opcodes.INVOKESTATIC, "java/lang/Math", "random", "()D", false);
        m.visitLdcInsn(1e9);
        m.visitInsn(Opcodes.DMUL);
        m.visitInsn(Opcodes.D2L);
        m.visitInsn(Opcodes.LADD);
        m.visitInsn(Opcodes.LRETURN);
        m.visitMaxs(0, 0);
        m.visitEnd();
        cw.visitEnd();
        Files.write(dir.resolve("Drawer.class"), cw.toByteArray());
    }

    private long drawWithSeed(long seed) throws Exception {
        SideLoader loader = new SideLoader(TeamPath.parse(dir.toString()), "test");
        loader.loadClass(TeamRuntime.class.getName()).getMethod("seed", long.class).invoke(null, seed);
        return (long) loader.loadClass("Drawer").getMethod("draw").invoke(null);
    }

    @Test
    void unseededRandomnessDrawsFromTheSidesStream() throws Exception {
        writeDrawer();
        assertThat(drawWithSeed(42)).isEqualTo(drawWithSeed(42)).isNotEqualTo(drawWithSeed(43));
    }

    @Test
    void eachLoaderHasItsOwnRuntime() throws Exception {
        SideLoader a = new SideLoader(TeamPath.parse(dir.toString()), "a");
        SideLoader b = new SideLoader(TeamPath.parse(dir.toString()), "b");
        assertThat(a.loadClass(TeamRuntime.class.getName())).isNotSameAs(b.loadClass(TeamRuntime.class.getName()))
                .isNotSameAs(TeamRuntime.class);
        // the robot API is shared with the host
        assertThat(a.loadClass("EDU.gatech.cc.is.util.Vec2")).isSameAs(EDU.gatech.cc.is.util.Vec2.class);
        // SMAS itself is out of a team's sight
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> a.loadClass("org.smas.sim.world.World"))
                .isInstanceOf(ClassNotFoundException.class);
    }
}
