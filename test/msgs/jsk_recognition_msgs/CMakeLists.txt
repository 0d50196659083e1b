cmake_minimum_required(VERSION 3.10)
project(jsk_recognition_msgs)
# Test-only: see package.xml.
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)
add_message_files(FILES BoundingBox.msg BoundingBoxArray.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)
