// The tracker as a plain node, for systems that run no nodelet manager.
#include <ros/ros.h>

#include "tracker_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "ogr3mot_tracker");
  ogr3mot::ros::TrackerRos tracker(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
