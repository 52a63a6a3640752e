<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rocket_core</name>
  <version>0.1.0</version>
  <description>Shared ROS-free pieces of the rocket twin: config schema, frames, Earth, schedule, load models, results; plus the thin ROS glue in rocket_core.ros.</description>
  <maintainer email="rocket-twin@example.com">Rocket twin maintainers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rocket_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
