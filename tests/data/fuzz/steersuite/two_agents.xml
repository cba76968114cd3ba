<?xml version="1.0" encoding="UTF-8"?>
<SteerBenchTestCase xmlns="http://www.magix.ucla.edu/steerbench">
  <header>
    <version>1.0</version>
    <name>two-agents</name>
    <worldBounds><xmin>-20</xmin><xmax>20</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-20</zmin><zmax>20</zmax></worldBounds>
  </header>
  <obstacle><xmin>-1</xmin><xmax>1</xmax><ymin>0</ymin><ymax>1</ymax><zmin>-3</zmin><zmax>3</zmax></obstacle>
  <circleObstacle><radius>0.5</radius><height>1</height><position><x>4</x><y>0</y><z>4</z></position></circleObstacle>
  <orientedBoxObstacle><thetaY>30</thetaY><size><x>2</x><y>1</y><z>1</z></size><position><x>-4</x><y>0</y><z>4</z></position></orientedBoxObstacle>
  <agent>
    <initialConditions><radius>0.5</radius><position><x>-10</x><y>0</y><z>0</z></position><direction><x>1</x><y>0</y><z>0</z></direction><speed>0</speed></initialConditions>
    <goalSequence><seekStaticTarget><targetLocation><x>10</x><y>0</y><z>0</z></targetLocation><desiredSpeed>1.3</desiredSpeed><timeDuration>1000.0</timeDuration></seekStaticTarget></goalSequence>
  </agent>
  <agentRegion>
    <numAgents>4</numAgents>
    <regionBounds><xmin>5</xmin><xmax>10</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-5</zmin><zmax>5</zmax></regionBounds>
    <initialConditions><radius>0.4</radius><direction><random>true</random></direction><speed>0</speed></initialConditions>
    <goalSequence><seekStaticTarget><targetLocation><random>true</random></targetLocation><desiredSpeed>1.2</desiredSpeed></seekStaticTarget></goalSequence>
  </agentRegion>
  <obstacleRegion><numObstacles>2</numObstacles><regionBounds><xmin>-15</xmin><xmax>-10</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-15</zmin><zmax>-10</zmax></regionBounds></obstacleRegion>
</SteerBenchTestCase>
