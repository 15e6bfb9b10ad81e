# The tau4d fleet's messages as a ROS 2 interface package (colcon build --packages-select
# tau4d_msgs). rosidl generates from msg/ exactly the IDL of tau4d's idl/tau4d_msgs.idl, so that
# `ros2 topic echo /tau4d/state tau4d_msgs/msg/UavState` reads a fleet's broadcasts.
cmake_minimum_required(VERSION 3.8)
project(tau4d_msgs)

find_package(ament_cmake REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/UavState.msg"
  "msg/Clock.msg"
  DEPENDENCIES builtin_interfaces)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
