cmake_minimum_required(VERSION 3.10)
project(vision_msgs)
# Test-only: see package.xml.
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs)
add_message_files(FILES BoundingBox3D.msg Detection3D.msg Detection3DArray.msg ObjectHypothesisWithPose.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs)
