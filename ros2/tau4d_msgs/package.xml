<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>tau4d_msgs</name>
  <version>0.3.0</version>
  <description>The messages of the tau4d DDS fleet (rt/tau4d/state, rt/tau4d/clock), so that ROS 2 tools can echo, record and replay a fleet's traffic.</description>
  <maintainer email="tau4d@example.org">tau4d</maintainer>
  <license>MIT</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
