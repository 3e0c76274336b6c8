package org.smas.fcl;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Collectors;

import org.smas.fcl.parse.Ast;
import org.smas.fcl.parse.Parser;

/**
 * A loaded FCL file: its compiled function blocks. Immutable and thread-safe; share one
 * instance between threads and give each thread its own {@link FuzzyEvaluator}.
 */
public final class FuzzySystem {
    private final String fileName;
    private final List<CompiledBlock> blocks;

    private FuzzySystem(String fileName, List<CompiledBlock> blocks) {
        this.fileName = fileName;
        this.blocks = List.copyOf(blocks);
    }

    /** Parses and compiles FCL text; {@code fileName} names it in error messages. */
    public static FuzzySystem parse(String text, String fileName) {
        Ast.FileAst file = Parser.parse(text, fileName);
        List<CompiledBlock> blocks = new ArrayList<>();
        Map<String, Ast.BlockAst> names = new HashMap<>();
        for (Ast.BlockAst b : file.blocks()) {
            Ast.BlockAst prev = names.putIfAbsent(b.name().toLowerCase(Locale.ROOT), b);
            if (prev != null) {
                throw new FclException(fileName, b.pos().line(), b.pos().column(),
                        "function block " + b.name() + " is defined twice (first at " + prev.pos() + ")");
            }
            blocks.add(BlockCompiler.compile(fileName, b));
        }
        return new FuzzySystem(fileName, blocks);
    }

    /** Loads a file (UTF-8). */
    public static FuzzySystem load(Path path) {
        String text;
        try {
            text = Files.readString(path, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new FclException(path.toString(), "cannot read: " + e, e);
        }
        return parse(text, path.toString());
    }

    /** Loads a classpath resource, e.g. {@code fromResource("fcl/avoidCollision.fcl")}. */
    public static FuzzySystem fromResource(String resource) {
        String name = resource.startsWith("/") ? resource.substring(1) : resource;
        ClassLoader loader = FuzzySystem.class.getClassLoader();
        InputStream in = loader == null ? ClassLoader.getSystemResourceAsStream(name) : loader.getResourceAsStream(name);
        if (in == null && Thread.currentThread().getContextClassLoader() != null) {
            in = Thread.currentThread().getContextClassLoader().getResourceAsStream(name);
        }
        if (in == null) {
            throw new FclException(resource, "no such resource on the classpath", null);
        }
        try (InputStream s = in) {
            return parse(new String(s.readAllBytes(), StandardCharsets.UTF_8), name);
        } catch (IOException e) {
            throw new FclException(resource, "cannot read: " + e, e);
        }
    }

    public String fileName() {
        return fileName;
    }

    public List<CompiledBlock> blocks() {
        return blocks;
    }

    public CompiledBlock firstBlock() {
        return blocks.get(0);
    }

    /** The block of that name (not case sensitive). */
    public CompiledBlock block(String name) {
        return findBlock(name).orElseThrow(() -> new IllegalArgumentException(fileName + " has no function block '"
                + name + "' (blocks: " + blocks.stream().map(CompiledBlock::name).collect(Collectors.joining(", "))
                + ")"));
    }

    public Optional<CompiledBlock> findBlock(String name) {
        return blocks.stream().filter(b -> b.name().equalsIgnoreCase(name)).findFirst();
    }
}
