package org.smas.teambots;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.objectweb.asm.ClassWriter;
import org.objectweb.asm.MethodVisitor;
import org.objectweb.asm.Opcodes;

/**
 * Writes tiny team class files as the JDK 1.1 compiler did: class-file version 45.3, no stack maps, unnamed
 * package, method references naming the interface that declares each robot method.
 */
public final class OldTeamClasses {
    private static final String SS = "EDU/gatech/cc/is/abstractrobot/ControlSystemSS";
    private static final String SOCSMALL = "LEDU/gatech/cc/is/abstractrobot/SocSmall;";
    private static final String SIMPLE = "EDU/gatech/cc/is/abstractrobot/SimpleInterface";
    private static final String BALL = "EDU/gatech/cc/is/abstractrobot/BallSensor";
    private static final String VEC2 = "EDU/gatech/cc/is/util/Vec2";

    private OldTeamClasses() {
    }

    /**
     * A chaser: steers at the ball at full speed, prints a line on its first step, picks a display string with
     * {@code Math.random()}. With {@code missingCall} it also calls {@code Vec2.octant()}, which the API lacks.
     */
    public static Path write(Path dir, String name, boolean missingCall) throws IOException {
        ClassWriter cw = new ClassWriter(ClassWriter.COMPUTE_MAXS);
        cw.visit(Opcodes.V1_1, Opcodes.ACC_PUBLIC | Opcodes.ACC_SUPER, name, null, SS, null);
        MethodVisitor init = cw.visitMethod(Opcodes.ACC_PUBLIC, "<init>", "()V", null, null);
        init.visitCode();
        init.visitVarInsn(Opcodes.ALOAD, 0);
        init.visitMethodInsn(Opcodes.INVOKESPECIAL, SS, "<init>", "()V", false);
        init.visitInsn(Opcodes.RETURN);
        init.visitMaxs(0, 0);
        init.visitEnd();

        MethodVisitor m = cw.visitMethod(Opcodes.ACC_PUBLIC, "TakeStep", "()I", null, null);
        m.visitCode();
        robot(m);
        m.visitMethodInsn(Opcodes.INVOKEINTERFACE, SIMPLE, "getTime", "()J", true);
        m.visitVarInsn(Opcodes.LSTORE, 1);
        // Vec2 ball = ((BallSensor) abstract_robot).getBall(t)
        robot(m);
        m.visitVarInsn(Opcodes.LLOAD, 1);
        m.visitMethodInsn(Opcodes.INVOKEINTERFACE, BALL, "getBall", "(J)L" + VEC2 + ";", true);
        m.visitVarInsn(Opcodes.ASTORE, 3);
        // setSteerHeading(t, ball.t); setSpeed(t, 1.0)
        robot(m);
        m.visitVarInsn(Opcodes.LLOAD, 1);
        m.visitVarInsn(Opcodes.ALOAD, 3);
        m.visitFieldInsn(Opcodes.GETFIELD, VEC2, "t", "D");
        m.visitMethodInsn(Opcodes.INVOKEINTERFACE, SIMPLE, "setSteerHeading", "(JD)V", true);
        robot(m);
        m.visitVarInsn(Opcodes.LLOAD, 1);
        m.visitInsn(Opcodes.DCONST_1);
        m.visitMethodInsn(Opcodes.INVOKEINTERFACE, SIMPLE, "setSpeed", "(JD)V", true);
        // on the first step: System.out.println("kick-off")
        org.objectweb.asm.Label later = new org.objectweb.asm.Label();
        m.visitVarInsn(Opcodes.LLOAD, 1);
        m.visitInsn(Opcodes.LCONST_0);
        m.visitInsn(Opcodes.LCMP);
        m.visitJumpInsn(Opcodes.IFNE, later);
        m.visitFieldInsn(Opcodes.GETSTATIC, "java/lang/System", "out", "Ljava/io/PrintStream;");
        m.visitLdcInsn("kick-off");
        m.visitMethodInsn(Opcodes.INVOKEVIRTUAL, "java/io/PrintStream", "println", "(Ljava/lang/String;)V", false);
        m.visitLabel(later);
        // setDisplayString(String.valueOf(Math.random()))
        robot(m);
        m.visitMethodInsn(Opcodes.INVOKESTATIC, "java/lang/Math", "random", "()D", false);
        m.visitMethodInsn(Opcodes.INVOKESTATIC, "java/lang/String", "valueOf", "(D)Ljava/lang/String;", false);
        m.visitMethodInsn(Opcodes.INVOKEINTERFACE, SIMPLE, "setDisplayString", "(Ljava/lang/String;)V", true);
        if (missingCall) {
            m.visitVarInsn(Opcodes.ALOAD, 3);
            m.visitMethodInsn(Opcodes.INVOKEVIRTUAL, VEC2, "octant", "()I", false);
            m.visitInsn(Opcodes.POP);
        }
        m.visitInsn(Opcodes.ICONST_0);
        m.visitInsn(Opcodes.IRETURN);
        m.visitMaxs(0, 0);
        m.visitEnd();
        cw.visitEnd();
        Path file = dir.resolve(name + ".class");
        Files.write(file, cw.toByteArray());
        return file;
    }

    private static void robot(MethodVisitor m) {
        m.visitVarInsn(Opcodes.ALOAD, 0);
        m.visitFieldInsn(Opcodes.GETFIELD, SS, "abstract_robot", SOCSMALL);
    }
}
