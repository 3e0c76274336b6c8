package org.smas.teambots.load;

import java.util.Set;
import org.objectweb.asm.ClassReader;
import org.objectweb.asm.ClassVisitor;
import org.objectweb.asm.ClassWriter;
import org.objectweb.asm.MethodVisitor;
import org.objectweb.asm.Opcodes;

/**
 * Rewrites a team's class file as it is loaded, keeping its version (1.1-era files stay 45.3, without stack
 * maps): {@code Math.random()} and {@code new Random()} draw from the match's seeded stream, the
 * transcendental {@code Math} functions become their {@code StrictMath} twins (the same result on every JVM),
 * and {@code System.out}/{@code err} and {@code printStackTrace()} reach the team's console.
 */
final class TeamRewriter {
    private static final String RUNTIME = TeamRuntime.class.getName().replace('.', '/');
    private static final Set<String> STRICT = Set.of("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "exp",
            "log", "log10", "pow", "cbrt", "sinh", "cosh", "tanh", "hypot", "expm1", "log1p");

    private TeamRewriter() {
    }

    static byte[] rewrite(byte[] classFile) {
        ClassReader reader = new ClassReader(classFile);
        // COMPUTE_MAXS only: the rewrites never change the stack at a branch target, so frames stay valid
        ClassWriter writer = new ClassWriter(reader, ClassWriter.COMPUTE_MAXS);
        reader.accept(new ClassVisitor(Opcodes.ASM9, writer) {
            @Override
            public MethodVisitor visitMethod(int access, String name, String descriptor, String signature,
                                             String[] exceptions) {
                return new Calls(super.visitMethod(access, name, descriptor, signature, exceptions));
            }
        }, 0);
        return writer.toByteArray();
    }

    private static final class Calls extends MethodVisitor {
        Calls(MethodVisitor next) {
            super(Opcodes.ASM9, next);
        }

        @Override
        public void visitFieldInsn(int opcode, String owner, String name, String descriptor) {
            if (opcode == Opcodes.GETSTATIC && owner.equals("java/lang/System")
                    && (name.equals("out") || name.equals("err"))) {
                super.visitFieldInsn(opcode, RUNTIME, name, descriptor);
                return;
            }
            super.visitFieldInsn(opcode, owner, name, descriptor);
        }

        @Override
        public void visitMethodInsn(int opcode, String owner, String name, String descriptor, boolean itf) {
            if (opcode == Opcodes.INVOKESTATIC && owner.equals("java/lang/Math")) {
                if (name.equals("random") && descriptor.equals("()D")) {
                    super.visitMethodInsn(opcode, RUNTIME, "random", descriptor, false);
                    return;
                }
                if (STRICT.contains(name)) {
                    super.visitMethodInsn(opcode, "java/lang/StrictMath", name, descriptor, false);
                    return;
                }
            }
            if (opcode == Opcodes.INVOKESPECIAL && owner.equals("java/util/Random") && name.equals("<init>")
                    && descriptor.equals("()V")) {
                super.visitMethodInsn(Opcodes.INVOKESTATIC, RUNTIME, "nextSeed", "()J", false);
                super.visitMethodInsn(opcode, owner, name, "(J)V", false);
                return;
            }
            if (opcode == Opcodes.INVOKEVIRTUAL && owner.startsWith("java/") && name.equals("printStackTrace")
                    && descriptor.equals("()V")) {
                super.visitMethodInsn(Opcodes.INVOKESTATIC, RUNTIME, name, "(Ljava/lang/Throwable;)V", false);
                return;
            }
            super.visitMethodInsn(opcode, owner, name, descriptor, itf);
        }
    }
}
