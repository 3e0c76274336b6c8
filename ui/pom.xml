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
  <artifactId>ui</artifactId>
  <name>SMAS ui</name>
  <description>The windows onto the headless simulator: control panel, replay viewer, fuzzy charts.</description>
  <properties>
    <app.mainClass>org.smas.ui.SimApp</app.mainClass>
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
      <artifactId>rcs</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>sim</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>coach</artifactId>
    </dependency>
    <dependency>
      <!-- hosts TeamBots teams in the simulator (smas sim with a teambots:CLASS side), found by ServiceLoader;
           compile scope, not runtime: the panel and replay screenshot tests also build TeamBots sides -->
      <groupId>org.smas</groupId>
      <artifactId>teambots</artifactId>
    </dependency>
    <dependency>
      <groupId>org.smas</groupId>
      <artifactId>sim</artifactId>
      <version>${project.version}</version>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>jfreechart</artifactId>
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
