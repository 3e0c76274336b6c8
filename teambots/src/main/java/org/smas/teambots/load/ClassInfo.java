package org.smas.teambots.load;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.objectweb.asm.ClassReader;
import org.objectweb.asm.ClassVisitor;
import org.objectweb.asm.FieldVisitor;
import org.objectweb.asm.MethodVisitor;
import org.objectweb.asm.Opcodes;

/** What linkage needs of a class file: its supertypes and the names and descriptors of its members. */
record ClassInfo(String name, String superName, List<String> interfaces, Set<String> fields, Set<String> methods) {

    static ClassInfo read(byte[] classFile) {
        Set<String> fields = new HashSet<>();
        Set<String> methods = new HashSet<>();
        String[] header = new String[2];
        List<String> interfaces = new ArrayList<>();
        new ClassReader(classFile).accept(new ClassVisitor(Opcodes.ASM9) {
            @Override
            public void visit(int version, int access, String name, String signature, String superName,
                              String[] itfs) {
                header[0] = name;
                header[1] = superName;
                interfaces.addAll(List.of(itfs == null ? new String[0] : itfs));
            }

            @Override
            public FieldVisitor visitField(int access, String name, String descriptor, String signature,
                                           Object value) {
                fields.add(name + ":" + descriptor);
                return null;
            }

            @Override
            public MethodVisitor visitMethod(int access, String name, String descriptor, String signature,
                                             String[] exceptions) {
                methods.add(name + descriptor);
                return null;
            }
        }, ClassReader.SKIP_CODE | ClassReader.SKIP_DEBUG | ClassReader.SKIP_FRAMES);
        return new ClassInfo(header[0], header[1], List.copyOf(interfaces), Set.copyOf(fields), Set.copyOf(methods));
    }
}
