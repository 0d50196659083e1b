cmake_minimum_required(VERSION 3.10)
project(autoware_msgs)
# Test-only: see package.xml.
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs)
add_message_files(FILES DTLane.msg WaypointState.msg Waypoint.msg Lane.msg LaneArray.msg
                  DetectedObject.msg DetectedObjectArray.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs)
