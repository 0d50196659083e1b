<?xml version="1.0"?>
<package format="2">
  <!-- Test-only stand-in for autoware_msgs (Autoware.AI 1.14, its last release), which Debian
       does not package: DetectedObjectArray and the messages it nests, with the real .msg
       fields (comments left out: they do not enter the MD5), so that the generated types and
       their MD5 sums are the real package's (checked in test/ros/test_autoware_adapters.cpp).
       Built only in the test workspace (scripts/build_workspace.sh, with tests). -->
  <name>autoware_msgs</name>
  <version>0.0.0</version>
  <description>Test-only copy of the autoware_msgs detected-object messages.</description>
  <maintainer email="maintainers@ogr3mot.invalid">ogr3mot maintainers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
