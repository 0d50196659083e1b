#pragma once

// What the C++ rostests share: polling with a timeout and a main that spins while tests run.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <functional>

namespace ogr3mot::test {

inline bool waitFor(const std::function<bool()>& condition, double timeout_s) {
  const ::ros::WallTime deadline = ::ros::WallTime::now() + ::ros::WallDuration(timeout_s);
  while (::ros::ok() && ::ros::WallTime::now() < deadline) {
    if (condition()) return true;
    ::ros::WallDuration(0.01).sleep();
  }
  return condition();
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
