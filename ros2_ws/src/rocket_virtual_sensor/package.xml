<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rocket_virtual_sensor</name>
  <version>0.1.0</version>
  <description>Virtual sensors: IMU, GNSS and ground truth on standard messages.</description>
  <maintainer email="rocket-twin@example.com">Rocket twin maintainers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rocket_core</exec_depend>
  <exec_depend>rocket_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>rocket_aero</exec_depend>
  <exec_depend>rocket_dynamics</exec_depend>
  <exec_depend>rocket_env</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
