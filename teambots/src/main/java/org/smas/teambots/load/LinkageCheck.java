package org.smas.teambots.load;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.objectweb.asm.ClassReader;
import org.objectweb.asm.ClassVisitor;
import org.objectweb.asm.FieldVisitor;
import org.objectweb.asm.Label;
import org.objectweb.asm.MethodVisitor;
import org.objectweb.asm.Opcodes;
import org.objectweb.asm.Type;

/**
 * Verifies a team's linkage before kick-off, instead of a {@code NoSuchMethodError} in the middle of a match:
 * reads every class of the team reachable from its main class, and resolves each class, field and method it
 * references (JVM rules: the class, its superclasses, its super-interfaces; name and exact descriptor) against
 * what this side's loader would give it — the team path, our TeamBots API and the JDK.
 */
public final class LinkageCheck {
    private final SideLoader loader;
    private final Map<String, ClassInfo> infos = new HashMap<>();
    private final Set<String> missing = new TreeSet<>();

    private LinkageCheck(SideLoader loader) {
        this.loader = loader;
    }

    /** What {@code mainClass} (binary name) needs that nobody provides; empty when it links. */
    public static List<String> missing(SideLoader loader, String mainClass) {
        LinkageCheck check = new LinkageCheck(loader);
        check.run(mainClass.replace('.', '/'));
        return List.copyOf(check.missing);
    }

    private void run(String main) {
        if (!loader.isTeamClass(main)) {
            missing.add("class " + main.replace('/', '.') + " (not on the team path)");
            return;
        }
        Deque<String> todo = new ArrayDeque<>(List.of(main));
        Set<String> seen = new HashSet<>(todo);
        while (!todo.isEmpty()) {
            String c = todo.pop();
            for (String ref : references(c)) {
                String owner = ref.split(" ")[1];
                if (loader.isTeamClass(owner) && seen.add(owner)) {
                    todo.push(owner);
                }
                check(ref, c);
            }
        }
    }

    /** Every reference of a class, as {@code class C}, {@code field C name:desc} or {@code method C name desc}. */
    private Set<String> references(String className) {
        Set<String> refs = new LinkedHashSet<>();
        byte[] bytes = loader.classBytes(className);
        new ClassReader(bytes).accept(new ClassVisitor(Opcodes.ASM9) {
            @Override
            public void visit(int version, int access, String name, String signature, String superName,
                              String[] itfs) {
                addType(refs, superName);
                for (String i : itfs == null ? new String[0] : itfs) {
                    addType(refs, i);
                }
            }

            @Override
            public FieldVisitor visitField(int access, String name, String descriptor, String signature,
                                           Object value) {
                addDescriptor(refs, descriptor);
                return null;
            }

            @Override
            public MethodVisitor visitMethod(int access, String name, String descriptor, String signature,
                                             String[] exceptions) {
                addDescriptor(refs, descriptor);
                return new Code(refs);
            }
        }, ClassReader.SKIP_DEBUG | ClassReader.SKIP_FRAMES);
        return refs;
    }

    private static final class Code extends MethodVisitor {
        private final Set<String> refs;

        Code(Set<String> refs) {
            super(Opcodes.ASM9);
            this.refs = refs;
        }

        @Override
        public void visitTypeInsn(int opcode, String type) {
            addType(refs, type);
        }

        @Override
        public void visitFieldInsn(int opcode, String owner, String name, String descriptor) {
            addType(refs, owner);
            addDescriptor(refs, descriptor);
            refs.add("field " + owner + " " + name + ":" + descriptor);
        }

        @Override
        public void visitMethodInsn(int opcode, String owner, String name, String descriptor, boolean itf) {
            addType(refs, owner);
            addDescriptor(refs, descriptor);
            if (!owner.startsWith("[") && !owner.startsWith("java/lang/invoke/")) {
                refs.add("method " + owner + " " + name + descriptor);
            }
        }

        @Override
        public void visitLdcInsn(Object value) {
            if (value instanceof Type t && t.getSort() != Type.METHOD) {
                addType(refs, t.getInternalName());
            }
        }

        @Override
        public void visitMultiANewArrayInsn(String descriptor, int dims) {
            addDescriptor(refs, descriptor);
        }

        @Override
        public void visitTryCatchBlock(Label start, Label end, Label handler, String type) {
            if (type != null) {
                addType(refs, type);
            }
        }
    }

    private static void addType(Set<String> refs, String internalOrArray) {
        if (internalOrArray != null) {
            addType(refs, internalOrArray.startsWith("[") ? Type.getType(internalOrArray)
                    : Type.getObjectType(internalOrArray));
        }
    }

    private static void addType(Set<String> refs, Type type) {
        Type t = type.getSort() == Type.ARRAY ? type.getElementType() : type;
        if (t.getSort() == Type.OBJECT) {
            refs.add("class " + t.getInternalName());
        }
    }

    private static void addDescriptor(Set<String> refs, String descriptor) {
        Type t = Type.getType(descriptor);
        if (t.getSort() == Type.METHOD) {
            addType(refs, t.getReturnType());
            for (Type a : t.getArgumentTypes()) {
                addType(refs, a);
            }
        } else {
            addType(refs, t);
        }
    }

    private void check(String ref, String user) {
        String[] parts = ref.split(" ");
        String owner = parts[1];
        boolean found = switch (parts[0]) {
            case "class" -> info(owner) != null;
            case "field" -> info(owner) == null || hasField(owner, parts[2], new HashSet<>());
            default -> info(owner) == null || hasMethod(owner, parts[2], new HashSet<>());
        };
        if (!found) {
            String member = parts.length > 2 ? "." + parts[2] : "";
            missing.add(parts[0] + " " + owner.replace('/', '.') + member + " (used by " + user.replace('/', '.')
                    + ")");
        }
    }

    private ClassInfo info(String internal) {
        if (infos.containsKey(internal)) {
            return infos.get(internal);
        }
        byte[] b = loader.classBytes(internal);
        ClassInfo info = b == null ? null : ClassInfo.read(b);
        infos.put(internal, info);
        return info;
    }

    private boolean hasField(String owner, String field, Set<String> visited) {
        ClassInfo c = owner == null || !visited.add(owner) ? null : info(owner);
        if (c == null) {
            return false;
        }
        if (c.fields().contains(field)) {
            return true;
        }
        for (String i : c.interfaces()) {
            if (hasField(i, field, visited)) {
                return true;
            }
        }
        return hasField(c.superName(), field, visited);
    }

    private boolean hasMethod(String owner, String method, Set<String> visited) {
        ClassInfo c = owner == null || !visited.add(owner) ? null : info(owner);
        if (c == null) {
            return false;
        }
        if (c.methods().contains(method) || hasMethod(c.superName(), method, visited)) {
            return true;
        }
        for (String i : c.interfaces()) {
            if (hasMethod(i, method, visited)) {
                return true;
            }
        }
        // an interface's class file names Object as its superclass, so Object's methods are found above
        return false;
    }
}
