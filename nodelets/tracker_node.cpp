// The tracker as a plain node, for systems that run no nodelet manager.
#include <ros/ros.h>

#include <exception>
#include <memory>

#include "tracker_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "ogr3mot_tracker");
  std::unique_ptr<ogr3mot::ros::TrackerRos> tracker;
  try {
    tracker = std::make_unique<ogr3mot::ros::TrackerRos>(ros::NodeHandle(), ros::NodeHandle("~"));
  } catch (const std::exception& error) {  // a bad config, model or device: say why, exit 1
    ROS_FATAL("ogr3mot tracker: cannot start: %s", error.what());
    return 1;
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
