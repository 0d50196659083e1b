<?xml version="1.0"?>
<package format="2">
  <!-- Test-only stand-in for vision_msgs as released for ROS Noetic (0.0.x), which Debian does
       not package: the message fields of the real .msg files, so that the generated types and
       their MD5 sums are the real package's (checked in test/ros/test_vision_msgs_adapter.cpp).
       Built only in the test workspace (scripts/build_workspace.sh, with tests). -->
  <name>vision_msgs</name>
  <version>0.0.0</version>
  <description>Test-only copy of the vision_msgs 0.0.x (ROS Noetic) 3D detection messages.</description>
  <maintainer email="maintainers@ogr3mot.invalid">ogr3mot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
