# tf2_msgs/msg/TFMessage only, with the definition of ROS 2 Jazzy's tf2_msgs (not on PyPI), so that
# its name, layout and type hash (RIHS01_e369d0f0...) equal what rviz, tf2 and Foxglove expect.
cmake_minimum_required(VERSION 3.8)
project(tf2_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/TFMessage.msg"
  DEPENDENCIES geometry_msgs
)
ament_export_dependencies(rosidl_default_runtime)
ament_package()
