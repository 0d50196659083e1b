<?xml version="1.0"?>
<package format="3">
  <name>ogr3mot</name>
  <version>0.1.0</version>
  <description>
    Learned online 3D multi-object tracker for LIDAR detections (OGR3MOT: Learnable Online Graph
    Representations for 3D Multi-Object Tracking), as a ROS 1 nodelet pipeline with a ROS-free C++
    core, a TorchScript neural message passing classifier on CUDA or CPU, and an offline CLI.
  </description>
  <maintainer email="maintainers@ogr3mot.invalid">ogr3mot maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>cv_bridge</depend>
  <depend>libopencv-dev</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>message_filters</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>roslib</depend>
  <depend>eigen</depend>
  <depend>libpcl-all-dev</depend>
  <depend>liblz4-dev</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>libtorch-dev</depend>

  <!-- Optional: each adapter nodelet is built where its message package is found (listed so
       that catkin builds one of the same workspace first). -->
  <build_depend>vision_msgs</build_depend>
  <build_depend>jsk_recognition_msgs</build_depend>
  <build_depend>autoware_msgs</build_depend>
  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
