// One tracker nodelet driven from several threads at once, with the heuristic classifier:
// detections at a high rate, ~reset calls, reconfigure of its thresholds, diagnostics, and
// unload / reload while all of them are in flight. scripts/tsan.sh builds it with
// ThreadSanitizer, where any data race inside ogr3mot fails the run; in the normal build it
// checks that every load tracks and that the manager (this process) survives every unload.
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <boost/make_shared.hpp>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "adapter_test_support.h"
#include "ros_test_support.h"

namespace {

using ogr3mot::test::car;
using ogr3mot::test::Received;
using ogr3mot::test::waitFor;

constexpr char kName[] = "/threads_tracker";

ogr3mot::Detection3DArray::Ptr frame(int k) {
  auto message = boost::make_shared<ogr3mot::Detection3DArray>();
  message->header.stamp = ros::Time::now();
  message->header.frame_id = "odom";  // the fixed frame: no transform needed
  for (int i = 0; i < 5; ++i) {       // five cars driving along x
    message->detections.push_back(car(10.0 * i + 0.5 * (k % 20), 3.0 * i));
  }
  return message;
}

// Calls `action` every `period_s` of wall time until `stop`.
std::thread repeat(const std::atomic<bool>& stop, double period_s, std::function<void()> action) {
  return std::thread([&stop, period_s, action = std::move(action)] {
    while (!stop) {
      action();
      ros::WallDuration(period_s).sleep();
    }
  });
}

TEST(TrackerThreads, CallbacksResetReconfigureAndUnloadFromSeveralThreads) {
  ros::NodeHandle params(kName);  // the nodelet's private namespace
  params.setParam("fixed_frame", "odom");
  params.setParam("classifier", "heuristic");
  ros::NodeHandle nh;
  Received<ogr3mot::Track3DArray> tracks;
  ros::Subscriber sub =
      nh.subscribe("/threads_tracks", 100, &Received<ogr3mot::Track3DArray>::on, &tracks);
  ros::Publisher pub = nh.advertise<ogr3mot::Detection3DArray>("/threads_detections", 100);
  nodelet::Loader loader(false);
  const nodelet::M_string remappings{{"detections", "/threads_detections"},
                                     {"tracks", "/threads_tracks"}};
  for (int round = 0; round < 3; ++round) {
    SCOPED_TRACE("load " + std::to_string(round));
    ASSERT_TRUE(loader.load(kName, "ogr3mot/TrackerNodelet", remappings, {}));
    ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() > 0; }, 30.0));
    const std::size_t tracked_before = tracks.all().size();
    std::atomic<bool> stop{false};
    std::atomic<int> sent{0};
    std::vector<std::thread> threads;
    threads.push_back(repeat(stop, 0.005, [&] { pub.publish(frame(sent++)); }));
    threads.push_back(repeat(stop, 0.05, [&] {
      std_srvs::Trigger reset;
      ros::service::call(std::string(kName) + "/reset", reset);  // fails once unloaded
    }));
    threads.push_back(repeat(stop, 0.05, [&, k = 0]() mutable {
      dynamic_reconfigure::Reconfigure tune;
      dynamic_reconfigure::DoubleParameter node_threshold;
      node_threshold.name = "node_threshold";
      node_threshold.value = ++k % 2 == 0 ? 0.4 : 0.6;
      tune.request.config.doubles.push_back(node_threshold);
      ros::service::call(std::string(kName) + "/set_parameters", tune);
    }));
    EXPECT_TRUE(waitFor([&] { return tracks.all().size() >= tracked_before + 50; }, 30.0))
        << "tracks published in this load: " << tracks.all().size() - tracked_before;
    // Unloaded while detections, resets and reconfigure calls are still arriving.
    EXPECT_TRUE(loader.unload(kName));
    ros::WallDuration(0.2).sleep();
    stop = true;
    for (std::thread& thread : threads) thread.join();
  }
}

}  // namespace

int main(int argc, char** argv) {
  return ogr3mot::test::runRosTests(argc, argv, "test_tracker_threads", 4);
}
