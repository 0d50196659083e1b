#pragma once

// What the C++ rostests share: polling with a timeout, a main that spins while tests run, and
// a car detection message.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <functional>

#include "../../nodelets/messages.h"

namespace ogr3mot::test {

inline bool waitFor(const std::function<bool()>& condition, double timeout_s) {
  const ::ros::WallTime deadline = ::ros::WallTime::now() + ::ros::WallDuration(timeout_s);
  while (::ros::ok() && ::ros::WallTime::now() < deadline) {
    if (condition()) return true;
    ::ros::WallDuration(0.01).sleep();
  }
  return condition();
}

// A car (4.5 x 1.9 x 1.6 m, heading along x) at (x, y) of the message's frame.
inline ogr3mot::Detection3D car(double x, double y, double score = 0.9) {
  ogr3mot::Detection3D d;
  d.pose.position.x = x;
  d.pose.position.y = y;
  d.pose.position.z = 0.8;
  d.pose.orientation.w = 1.0;
  d.size.x = 4.5;
  d.size.y = 1.9;
  d.size.z = 1.6;
  d.label = "car";
  d.score = static_cast<float>(score);
  return d;
}

inline int runRosTests(int argc, char** argv, const char* node_name, int spinner_threads) {
  testing::InitGoogleTest(&argc, argv);
  ::ros::init(argc, argv, node_name);
  ::ros::AsyncSpinner spinner(spinner_threads);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ::ros::shutdown();
  return result;
}

}  // namespace ogr3mot::test
