<?xml version="1.0" encoding="UTF-8"?>
<!-- A regression input for the SteerSuite reader: regions holding 20,000
     obstacles and 20,000 agents. Placing each apart by checking every one
     before it took minutes under the fuzzer; the builder's index makes it
     milliseconds. Written for ADAPT (MIT). -->
<SteerBenchTestCase xmlns="http://www.magix.ucla.edu/steerbench">
  <header><version>1.0</version><name>crowded-regions</name>
    <worldBounds><xmin>-150</xmin><xmax>150</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-150</zmin><zmax>150</zmax></worldBounds>
  </header>
  <obstacleRegion><numObstacles>20000</numObstacles>
    <regionBounds><xmin>-150</xmin><xmax>150</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-150</zmin><zmax>0</zmax></regionBounds>
  </obstacleRegion>
  <agentRegion><numAgents>20000</numAgents>
    <regionBounds><xmin>-150</xmin><xmax>150</xmax><ymin>0</ymin><ymax>0</ymax><zmin>0</zmin><zmax>150</zmax></regionBounds>
    <initialConditions><radius>0.4</radius><speed>0</speed></initialConditions>
    <goalSequence><seekStaticTarget><targetLocation><random>true</random></targetLocation><desiredSpeed>1.3</desiredSpeed></seekStaticTarget></goalSequence>
  </agentRegion>
</SteerBenchTestCase>
