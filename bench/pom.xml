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
  <artifactId>bench</artifactId>
  <name>SMAS bench</name>
  <description>JMH micro-benchmarks and whole-match benchmarks (scripts/smas bench).</description>
  <properties>
    <app.mainClass>org.smas.bench.Bench</app.mainClass>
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
      <artifactId>sim</artifactId>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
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
