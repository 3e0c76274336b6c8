<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.smas</groupId>
    <artifactId>smas-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>match</artifactId>
  <name>SMAS match</name>
  <description>Whole matches: the match launcher (processes or one JVM), summaries, tournaments, leagues and the design's experiments.</description>
  <properties>
    <app.mainClass>org.smas.match.MatchMain</app.mainClass>
    <!-- where the system tests take the other modules' jars from (ROOT/<module>/target/smas-<module>.jar) -->
    <smas.jars.root>${maven.multiModuleProjectDirectory}</smas.jars.root>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>netcommon</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>sim</artifactId>
    </dependency>
    <dependency>
      <!-- TeamBots teams on a side of an in-process match -->
      <groupId>org.smas</groupId>
      <artifactId>teambots</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>coach</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>rcs</artifactId>
    </dependency>
    <dependency>
      <!-- TeamBots teams in leagues (teambots depends on sim only) -->
      <groupId>org.smas</groupId>
      <artifactId>teambots</artifactId>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>
    <dependency>
      <groupId>org.hdrhistogram</groupId>
      <artifactId>HdrHistogram</artifactId>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>runtime</scope>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>jfreechart</artifactId>
    </dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <systemPropertyVariables>
            <smas.root>${smas.jars.root}</smas.root>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
