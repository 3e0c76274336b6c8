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
  <artifactId>coach</artifactId>
  <name>SMAS coach</name>
  <description>The coaching system: permits, goalie swap, pass planning.</description>
  <properties>
    <app.mainClass>org.smas.coach.CoachMain</app.mainClass>
    <tests.excludedGroups>none</tests.excludedGroups>
  </properties>

  <profiles>
    <profile>
      <!-- -DskipSystemTests leaves out the tests tagged "system" (they start a coach process) -->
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
      <artifactId>netcommon</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>vision</artifactId>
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
          <excludedGroups>${tests.excludedGroups}</excludedGroups>
          <systemPropertyValues>
            <smas.logs>${project.build.directory}/system-logs</smas.logs>
          </systemPropertyValues>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
