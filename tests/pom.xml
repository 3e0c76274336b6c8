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
  <artifactId>tests</artifactId>
  <name>SMAS tests</name>
  <description>Cross-process system tests and the regression matches.</description>
  <properties>
    <tests.excludedGroups>none</tests.excludedGroups>
    <smas.rerecord>false</smas.rerecord>
    <!-- where the system tests take the other modules' jars from (ROOT/<module>/target/smas-<module>.jar) -->
    <smas.jars.root>${maven.multiModuleProjectDirectory}</smas.jars.root>
  </properties>

  <profiles>
    <profile>
      <id>skip-system-tests</id>
      <activation>
        <property>
          <name>skipSystemTests</name>
          <value>true</value>
        </property>
      </activation>
      <properties>
        <tests.excludedGroups>system</tests.excludedGroups>
      </properties>
    </profile>
  </profiles>

  <dependencies>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>match</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>netcommon</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>sim</artifactId>
    </dependency>
    <dependency>
      <!-- not used as a library: it makes the reactor package smas-ui.jar (smas sim) before these tests run it -->
      <groupId>org.smas</groupId>
      <artifactId>ui</artifactId>
      <scope>test</scope>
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
        <!-- System tests (JUnit tag "system") start real processes from the other modules' jars; the
             reactor packages those modules before this one tests. -DskipSystemTests leaves them out. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <excludedGroups>${tests.excludedGroups}</excludedGroups>
          <!-- a hung process never hangs CI: each test has its own @Timeout, this is the last resort -->
          <forkedProcessTimeoutInSeconds>900</forkedProcessTimeoutInSeconds>
          <!-- systemPropertyVariables: surefire has no "systemPropertyValues" parameter -->
          <systemPropertyVariables>
            <smas.rerecord>${smas.rerecord}</smas.rerecord>
            <smas.root>${smas.jars.root}</smas.root>
            <smas.regression.dir>${project.basedir}/src/test/resources/regression</smas.regression.dir>
            <smas.logs>${project.build.directory}/system-logs</smas.logs>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
