package org.smas.teambots.load;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.DataInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.objectweb.asm.ClassReader;
import org.objectweb.asm.ClassVisitor;
import org.objectweb.asm.MethodVisitor;
import org.objectweb.asm.Opcodes;
import org.smas.protocol.Side;
import org.smas.sim.play.TeamKind;
import org.smas.teambots.OldTeamClasses;
import org.smas.teambots.Teams;
import org.smas.teambots.host.TeamBotsMatch;
import org.smas.teambots.host.TeamBotsTeam;

/** Loading TeamBots teams: old and new class files, and refusal before kick-off with the missing name. */
class TeamLoadingTest {

    @TempDir
    Path dir;

    @Test
    void aClassFileOfVersion45LoadsAndPlays() throws Exception {
        Path file = OldTeamClasses.write(dir, "OldChaser", false);
        try (DataInputStream in = new DataInputStream(Files.newInputStream(file))) {
            in.readInt();
            assertThat(in.readUnsignedShort()).isEqualTo(3);
            assertThat(in.readUnsignedShort()).isEqualTo(45);
        }
        TeamBotsTeam team = TeamBotsTeam.load(TeamPath.parse(dir.toString()), "OldChaser");
        TeamBotsMatch.Result r = new TeamBotsMatch(team, Side.EAST, TeamKind.DMOD, 3, 0.1).play(null);
        assertThat(r.failures()).isZero();
        assertThat(r.ticks()).isEqualTo(240);
        // printed once per robot on its first step, into the team's console, not the terminal
        assertThat(r.console()).hasSize(5).allMatch(line -> line.equals("east: kick-off"));
        assertThat(r.displayStrings()).allSatisfy(s -> assertThat(Double.parseDouble(s)).isBetween(0.0, 1.0));
        // Math.random() was rewritten to the match's stream: the same seed draws the same numbers
        assertThat(new TeamBotsMatch(team, Side.EAST, TeamKind.DMOD, 3, 0.1).play(null).displayStrings())
                .isEqualTo(r.displayStrings());
    }

    @Test
    void aTeamJarLoadsLikeAClassFolder() throws Exception {
        OldTeamClasses.write(dir, "OldChaser", false);
        Path jar = dir.resolve("team.jar");
        try (var out = new java.util.jar.JarOutputStream(Files.newOutputStream(jar))) {
            out.putNextEntry(new java.util.jar.JarEntry("OldChaser.class"));
            out.write(Files.readAllBytes(dir.resolve("OldChaser.class")));
        }
        Files.delete(dir.resolve("OldChaser.class"));
        assertThat(TeamBotsTeam.load(TeamPath.parse(jar.toString()), "OldChaser").className()).isEqualTo("OldChaser");
    }

    @Test
    void aTeamNeedingAMemberWeLackIsRefusedWithItsName() throws IOException {
        OldTeamClasses.write(dir, "NeedsOctant", true);
        assertThatThrownBy(() -> TeamBotsTeam.load(TeamPath.parse(dir.toString()), "NeedsOctant"))
                .isInstanceOfSatisfying(TeamRefused.class, e -> assertThat(e.missing())
                        .containsExactly("method EDU.gatech.cc.is.util.Vec2.octant()I (used by NeedsOctant)"));
    }

    @Test
    void aMissingClassIsNamed() {
        assertThatThrownBy(() -> TeamBotsTeam.load(TeamPath.parse(dir.toString()), "Absent"))
                .isInstanceOfSatisfying(TeamRefused.class, e -> assertThat(e.missing())
                        .containsExactly("class Absent (not on the team path)"));
    }

    @Test
    void ourOwnTeamsLink() throws Exception {
        for (String t : new String[] {Teams.MAN_MARKING, Teams.FAST_BREAK, Teams.PACKED_DEFENCE}) {
            assertThat(Teams.own(t).label()).isEqualTo("teambots:" + t);
        }
    }

    @Test
    void manMarkingNamesTheDeclaringInterfacesAsShippedBinariesDo() throws IOException {
        Set<String> owners = new TreeSet<>();
        MethodVisitor calls = new MethodVisitor(Opcodes.ASM9) {
            @Override
            public void visitMethodInsn(int op, String owner, String name, String desc, boolean itf) {
                if (owner.startsWith("EDU/")) {
                    owners.add(owner.substring(owner.lastIndexOf('/') + 1) + "." + name);
                }
            }
        };
        new ClassReader(Files.readAllBytes(Teams.FOLDER.resolve("smasteams/ManMarking.class")))
                .accept(new ClassVisitor(Opcodes.ASM9) {
                    @Override
                    public MethodVisitor visitMethod(int access, String n, String d, String s, String[] e) {
                        return calls;
                    }
                }, 0);
        assertThat(owners).contains("BallSensor.getBall", "GoalSensor.getOurGoal", "KinSensor.getTeammates",
                "KickActuator.kick", "SimpleInterface.setSpeed").noneMatch(o -> o.startsWith("SocSmall."));
    }

    @Test
    void aSidesSpecNamesTheClass() throws Exception {
        TeamPath path = TeamPath.parse(Teams.FOLDER.toString());
        assertThat(TeamBotsTeam.fromSpec("teambots:" + Teams.FAST_BREAK, path).className()).isEqualTo(Teams.FAST_BREAK);
        assertThatThrownBy(() -> TeamBotsTeam.fromSpec("teambots:", path)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> TeamBotsTeam.fromSpec("teambots:X", null)).hasMessageContaining("--team-path");
        assertThat(TeamBotsTeam.isSpec("dmod")).isFalse();
    }

    @Test
    void aTeamPathEntryMustExist() {
        assertThatThrownBy(() -> TeamPath.parse(dir.resolve("nowhere").toString()))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("nowhere");
    }
}
