<?xml version="1.0"?>
<package format="2">
  <!-- Test-only stand-in for jsk_recognition_msgs (ROS Noetic release), which Debian does not
       package: the two box messages with the real .msg fields, so that the generated types and
       their MD5 sums are the real package's (checked in test/ros/test_jsk_adapters.cpp).
       Built only in the test workspace (scripts/build_workspace.sh, with tests). -->
  <name>jsk_recognition_msgs</name>
  <version>0.0.0</version>
  <description>Test-only copy of the jsk_recognition_msgs bounding box messages.</description>
  <maintainer email="maintainers@ogr3mot.invalid">ogr3mot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
