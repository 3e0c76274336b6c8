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
  <artifactId>rcs</artifactId>
  <name>SMAS rcs</name>
  <description>Robot control system: one process per robot, behaviours with fuzzy avoidance and passing.</description>
  <properties>
    <app.mainClass>org.smas.rcs.RcsMain</app.mainClass>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>netcommon</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>fcl</artifactId>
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
    </plugins>
  </build>
</project>
