<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rocket_recovery</name>
  <version>0.1.0</version>
  <description>Recovery: parachute triggers, inflation (Macha) and drag.</description>
  <maintainer email="rocket-twin@example.com">Rocket twin maintainers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rocket_core</exec_depend>
  <exec_depend>rocket_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
