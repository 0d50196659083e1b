// The tracker as a plain node, for systems that run no nodelet manager.
#include <ros/ros.h>

#include <exception>
#include <iostream>
#include <memory>

#include "tracker_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "ogr3mot_tracker");
  std::unique_ptr<ogr3mot::ros::TrackerRos> tracker;
  try {
    tracker = std::make_unique<ogr3mot::ros::TrackerRos>(ros::NodeHandle(), ros::NodeHandle("~"));
  } catch (const std::exception& error) {  // a bad config, model or device: say why, exit 1
    ROS_FATAL("ogr3mot tracker: cannot start: %s", error.what());
    // rosconsole does not flush a message logged just before main returns (measured: nothing
    // reached the terminal), so the reason goes to stderr directly as well.
    std::cerr << "ogr3mot tracker: cannot start: " << error.what() << std::endl;
    return 1;
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
