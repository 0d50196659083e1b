// The tracker pipeline through real nodelets: detections in a moving sensor frame -> tracks in
// the fixed frame, markers with deletion, the time-jump reset, diagnostics, malformed input, one
// output per input, zero-copy delivery inside one process, and the warning on stamps far from
// the clock.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <std_srvs/Trigger.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <boost/make_shared.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <set>
#include <vector>

#include "ogr3mot/Detection3DArray.h"
#include "ogr3mot/Track3DArray.h"
#include "ros_test_support.h"

namespace {

using ogr3mot::test::car;
using ogr3mot::test::waitFor;

template <typename M>
class Inbox {
 public:
  void onMessage(const typename M::ConstPtr& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.push_back(message);
  }
  std::vector<typename M::ConstPtr> all() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_.size();
  }

 private:
  std::mutex mutex_;
  std::vector<typename M::ConstPtr> messages_;
};

class Pipeline : public ::testing::Test {
 protected:
  void SetUp() override {
    detections_ = nh_.advertise<ogr3mot::Detection3DArray>("/detections", 20);
    tracks_sub_ = nh_.subscribe("/tracks", 50, &Inbox<ogr3mot::Track3DArray>::onMessage, &tracks_);
    markers_sub_ = nh_.subscribe("/track_markers", 50,
                                 &Inbox<visualization_msgs::MarkerArray>::onMessage, &markers_);
    diagnostics_sub_ = nh_.subscribe(
        "/diagnostics", 50, &Inbox<diagnostic_msgs::DiagnosticArray>::onMessage, &diagnostics_);
    // /tf published by hand, not by a TransformBroadcaster, so the test can wait until the
    // tracker's tf listener is connected: a transform sent before that is lost, and the
    // detections stamped with it wait for it in vain.
    tf_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 100);
    // The marker nodelet subscribes to the detections too, and may connect the manager before
    // the tracker has subscribed: the tracker's first report with values says it has, a second
    // after it advertised the tracks (time for this test's connection to them to complete).
    // diagnostic_updater's placeholder ("Node starting up", no values) comes at once.
    ASSERT_TRUE(waitFor(
        [&] {
          return detections_.getNumSubscribers() > 0 && tf_.getNumSubscribers() > 0 &&
                 tracks_sub_.getNumPublishers() > 0 && markers_sub_.getNumPublishers() > 0 &&
                 !diagnosticValue("messages received").empty();
        },
        30.0));
  }

  // One frame: the sensor sits at x = sensor_x of odom; detections are given in its frame.
  // A frame that is `answered` is waited for on /tracks before the next goes out: the nodelet
  // keeps only the newest of the frames that are ready at once (counted as queue_full), so on a
  // loaded machine a burst would lose frames that this test counts.
  void publish(double t, const std::string& frame, double sensor_x,
               std::vector<ogr3mot::Detection3D> detections, bool answered = true) {
    const ros::Time stamp = start_ + ros::Duration(t);
    geometry_msgs::TransformStamped transform;
    transform.header.stamp = stamp;
    transform.header.frame_id = "odom";
    transform.child_frame_id = "lidar";
    transform.transform.translation.x = sensor_x;
    transform.transform.rotation.w = 1.0;
    tf2_msgs::TFMessage transforms;
    transforms.transforms.push_back(transform);
    tf_.publish(transforms);
    auto message = boost::make_shared<ogr3mot::Detection3DArray>();
    message->header.stamp = stamp;
    message->header.frame_id = frame;
    message->detections = std::move(detections);
    detections_.publish(message);
    if (!answered) return;
    ++expected_answers_;
    EXPECT_TRUE(waitFor([&] { return tracks_.size() >= expected_answers_; }, 10.0))
        << "no answer to the frame at t = " << t
        << " s; tracker diagnostics: " << diagnosticReport();
  }

  // The summary message of the newest tracker status ("" before any).
  std::string diagnosticSummary() {
    const auto received = diagnostics_.all();
    for (auto it = received.rbegin(); it != received.rend(); ++it) {
      for (const auto& status : (*it)->status) {
        if (status.name.find("tracker") != std::string::npos) return status.message;
      }
    }
    return "";
  }

  // Every key: value of the newest tracker status, for failure messages.
  std::string diagnosticReport() {
    const auto received = diagnostics_.all();
    for (auto it = received.rbegin(); it != received.rend(); ++it) {
      for (const auto& status : (*it)->status) {
        if (status.name.find("tracker") == std::string::npos) continue;
        std::string report = status.message;
        for (const auto& entry : status.values) report += "; " + entry.key + ": " + entry.value;
        return report;
      }
    }
    return "none received";
  }

  std::string diagnosticValue(const std::string& key) {
    const auto received = diagnostics_.all();
    for (auto it = received.rbegin(); it != received.rend(); ++it) {
      for (const auto& status : (*it)->status) {
        if (status.name.find("tracker") == std::string::npos) continue;
        for (const auto& entry : status.values) {
          if (entry.key == key) return entry.value;
        }
      }
    }
    return "";
  }

  ros::NodeHandle nh_;
  ros::Publisher detections_;
  ros::Publisher tf_;
  ros::Subscriber tracks_sub_, markers_sub_, diagnostics_sub_;
  Inbox<ogr3mot::Track3DArray> tracks_;
  Inbox<visualization_msgs::MarkerArray> markers_;
  Inbox<diagnostic_msgs::DiagnosticArray> diagnostics_;
  ros::Time start_ = ros::Time::now();
  std::size_t expected_answers_ = 0;
};

TEST_F(Pipeline, EndToEnd) {
  // 1. A parked car at x = 12 of odom seen from a sensor driving at 4 m/s: tracks come out in
  //    odom at the car's place; every input message gives one output message.
  for (int k = 0; k < 6; ++k) {
    const double t = 0.5 * k;
    const double sensor_x = 4.0 * t;
    publish(t, "lidar", sensor_x, {car(12.0 - sensor_x, 1.0)});
  }
  ASSERT_EQ(tracks_.size(), 6u);
  const auto last = tracks_.all().back();
  EXPECT_EQ(last->header.frame_id, "odom");
  EXPECT_EQ(last->header.stamp, start_ + ros::Duration(2.5));
  ASSERT_EQ(last->tracks.size(), 1u);
  EXPECT_NEAR(last->tracks[0].pose.position.x, 12.0, 0.3);
  EXPECT_NEAR(last->tracks[0].pose.position.y, 1.0, 0.3);
  EXPECT_EQ(last->tracks[0].label, "car");
  const std::uint32_t track_id = last->tracks[0].id;
  ASSERT_TRUE(waitFor([&] { return !markers_.all().empty(); }, 5.0));

  // 2. Malformed input: a NaN box, an unknown label, an empty array and a frame tf has never
  //    heard of neither crash nor stall the nodelet; the valid messages still get answers.
  std::vector<ogr3mot::Detection3D> bad = {car(std::numeric_limits<double>::quiet_NaN(), 0.0),
                                           car(12.0 - 12.0, 1.0)};
  bad[1].label = "spaceship";
  publish(3.0, "lidar", 12.0, bad);
  publish(3.5, "nowhere", 14.0, {car(1.0, 1.0)}, false);
  publish(4.0, "odom", 16.0, {});
  ASSERT_EQ(tracks_.size(), 8u);

  // 3. The car stays unseen: its track ends (1.5 s) and its markers are deleted.
  for (double t = 4.5; t <= 6.0; t += 0.5) publish(t, "odom", 4.0 * t, {});
  ASSERT_EQ(tracks_.size(), 12u);
  EXPECT_TRUE(tracks_.all().back()->tracks.empty());
  const auto deleted = [&] {
    for (const auto& array : markers_.all()) {
      for (const auto& marker : array->markers) {
        if (marker.action == visualization_msgs::Marker::DELETE && marker.ns == "boxes" &&
            marker.id == static_cast<int>(track_id)) {
          return true;
        }
      }
    }
    return false;
  };
  EXPECT_TRUE(waitFor(deleted, 5.0));

  // 4. Time jumps back by 5 s (a bag loop): the tracker resets and keeps answering.
  publish(6.5, "odom", 0.0, {car(30.0, 0.0)});
  publish(7.0, "odom", 0.0, {car(30.5, 0.0)});
  publish(1.5, "odom", 0.0, {car(30.0, 0.0)});
  publish(2.0, "odom", 0.0, {car(30.5, 0.0)});
  ASSERT_EQ(tracks_.size(), 16u);
  EXPECT_EQ(tracks_.all().back()->tracks.size(), 1u);  // re-initialised on the new timeline

  // The reset service drops the tracks: the next answer has none, although the car is seen.
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("/ogr3mot_tracker/reset", reset));
  EXPECT_TRUE(reset.response.success);
  std::set<std::uint32_t> ids_before_reset;
  for (const auto& array : tracks_.all()) {
    for (const auto& track : array->tracks) ids_before_reset.insert(track.id);
  }
  publish(2.5, "odom", 0.0, {car(31.0, 0.0)});
  ASSERT_EQ(tracks_.size(), 17u);
  EXPECT_TRUE(tracks_.all().back()->tracks.empty());
  // The id contract: a track after the resets (time jump and service) has an id never seen before.
  publish(3.0, "odom", 0.0, {car(31.5, 0.0)});
  publish(3.5, "odom", 0.0, {car(32.0, 0.0)});
  ASSERT_EQ(tracks_.size(), 19u);
  ASSERT_EQ(tracks_.all().back()->tracks.size(), 1u);
  EXPECT_EQ(ids_before_reset.count(tracks_.all().back()->tracks[0].id), 0u);

  // 5. Diagnostics: counted drops and rejections, the reset, per-stage latency; and the
  //    books balance: 20 messages in, 19 answered + 1 dropped with a reason (the 'nowhere'
  //    message, after waiting ~tf_timeout for a transform that never came).
  ASSERT_TRUE(waitFor([&] { return diagnosticValue("dropped: transform_timeout") == "1"; }, 10.0));
  ASSERT_TRUE(
      waitFor([&] { return diagnosticValue("tracker resets (time jumped back)") == "1"; }, 5.0));
  EXPECT_EQ(diagnosticValue("rejected detections: non_finite"), "1");
  EXPECT_EQ(diagnosticValue("rejected detections: unknown_class"), "1");
  EXPECT_FALSE(diagnosticValue("graph build (ms, mean)").empty());
  // The nodelet's own time per frame, conversion to publication: above zero, mean <= max.
  const double processing_mean = std::stod(diagnosticValue("frame processing (ms, mean)"));
  EXPECT_GT(processing_mean, 0.0);
  EXPECT_LE(processing_mean, std::stod(diagnosticValue("frame processing (ms, max)")));
  EXPECT_FALSE(diagnosticValue("input rate (Hz)").empty());
  const std::size_t answered = tracks_.size();
  EXPECT_EQ(answered + 1, 20u);
  // Diagnostics come once a second: wait for a report that has seen every message.
  EXPECT_TRUE(waitFor(
      [&] {
        return diagnosticValue("messages received") == "20" &&
               diagnosticValue("messages published") == "19";
      },
      5.0));
  EXPECT_EQ(diagnosticValue("messages dropped"), "1");
  EXPECT_EQ(diagnosticValue("tracker resets (service)"), "1");
  EXPECT_EQ(diagnosticValue("nodelet"), "/ogr3mot_tracker");
  // No detections for longer than ~input_timeout (1 s) after the first: the status says so.
  EXPECT_TRUE(waitFor([&] { return diagnosticSummary().find("no detections for") == 0; }, 5.0))
      << diagnosticSummary();
}

// Inside one process, two consumers of the tracker's output get the very object it published.
TEST(PipelineInProcess, TracksReachEveryConsumerWithoutACopy) {
  nodelet::Loader loader(false);
  nodelet::M_string remappings{{"detections", "/zc_detections"}, {"tracks", "/zc_tracks"}};
  ros::NodeHandle("~zero_copy_tracker").setParam("fixed_frame", "odom");
  ASSERT_TRUE(loader.load("/zero_copy_tracker", "ogr3mot/TrackerNodelet", remappings, {}));
  ros::NodeHandle nh;
  Inbox<ogr3mot::Track3DArray> first, second;
  ros::Subscriber a =
      nh.subscribe("/zc_tracks", 10, &Inbox<ogr3mot::Track3DArray>::onMessage, &first);
  ros::Subscriber b =
      nh.subscribe("/zc_tracks", 10, &Inbox<ogr3mot::Track3DArray>::onMessage, &second);
  ros::Publisher pub = nh.advertise<ogr3mot::Detection3DArray>("/zc_detections", 10);
  ASSERT_TRUE(
      waitFor([&] { return pub.getNumSubscribers() > 0 && a.getNumPublishers() > 0; }, 20.0));
  auto message = boost::make_shared<ogr3mot::Detection3DArray>();
  message->header.stamp = ros::Time::now();
  message->header.frame_id = "odom";
  message->detections.push_back(car(5.0, 0.0));
  pub.publish(message);
  ASSERT_TRUE(waitFor([&] { return first.size() == 1 && second.size() == 1; }, 10.0));
  EXPECT_EQ(first.all()[0].get(), second.all()[0].get()) << "the tracks were copied";
  EXPECT_TRUE(loader.unload("/zero_copy_tracker"));
}

// A bag played without simulated time: stamps ~1.8e9 s behind the wall clock. The frames are
// tracked, and one warning, under the nodelet's name, says what to do.
TEST(PipelineInProcess, StampsFarFromTheClockGetOneWarningThatSaysWhatToDo) {
  nodelet::Loader loader(false);
  nodelet::M_string remappings{{"detections", "/old_detections"}, {"tracks", "/old_tracks"}};
  ros::NodeHandle("/old_stamp_tracker").setParam("fixed_frame", "odom");
  ASSERT_TRUE(loader.load("/old_stamp_tracker", "ogr3mot/TrackerNodelet", remappings, {}));
  ros::NodeHandle nh;
  Inbox<ogr3mot::Track3DArray> tracks;
  Inbox<rosgraph_msgs::Log> log;
  ros::Subscriber sub =
      nh.subscribe("/old_tracks", 10, &Inbox<ogr3mot::Track3DArray>::onMessage, &tracks);
  ros::Subscriber rosout =
      nh.subscribe("/rosout", 100, &Inbox<rosgraph_msgs::Log>::onMessage, &log);
  ros::Publisher pub = nh.advertise<ogr3mot::Detection3DArray>("/old_detections", 10);
  ASSERT_TRUE(
      waitFor([&] { return pub.getNumSubscribers() > 0 && sub.getNumPublishers() > 0; }, 20.0));
  for (int k = 0; k < 3; ++k) {
    auto message = boost::make_shared<ogr3mot::Detection3DArray>();
    message->header.stamp = ros::Time(1000.0 + 0.5 * k);  // a bag's stamps, on wall time
    message->header.frame_id = "odom";
    message->detections.push_back(car(10.0, 0.0));
    pub.publish(message);
    ros::WallDuration(0.2).sleep();
  }
  ASSERT_TRUE(waitFor([&] { return tracks.size() == 3; }, 10.0));
  const auto warnings = [&] {
    std::size_t count = 0;
    for (const auto& line : log.all()) {
      const std::string& text = line->msg;
      if (text.find("detection stamps are") == std::string::npos) continue;
      EXPECT_EQ(text.rfind("/old_stamp_tracker: ", 0), 0u) << text;
      EXPECT_NE(text.find("behind the ROS clock (wall time)"), std::string::npos) << text;
      EXPECT_NE(text.find("/use_sim_time true"), std::string::npos) << text;
      EXPECT_NE(text.find("rosbag play --clock"), std::string::npos) << text;
      ++count;
    }
    return count;
  };
  EXPECT_TRUE(waitFor([&] { return warnings() >= 1; }, 5.0));
  EXPECT_EQ(warnings(), 1u) << "one warning, not one per frame";
  EXPECT_TRUE(loader.unload("/old_stamp_tracker"));
}

// A model that throws (here on frames of more than 5 detections; in the field a TorchScript
// error, CUDA out of memory, ...) drops that frame as 'tracker_error' and resets the tracker;
// after 3 failures in a row the heuristic classifier takes over. The manager (here: this test
// process) survives.
TEST(PipelineInProcess, AThrowingClassifierDropsFramesThenFallsBackToTheHeuristic) {
  nodelet::Loader loader(false);
  nodelet::M_string remappings{{"detections", "/fault_detections"}, {"tracks", "/fault_tracks"}};
  ros::NodeHandle params("/fault_tracker");  // the nodelet's private namespace
  params.setParam("fixed_frame", "odom");
  params.setParam("config_file", std::string(OGR3MOT_SOURCE_DIR) + "/config/tracker.yaml");
  params.setParam("classifier", "nmp");
  params.setParam("model_path", OGR3MOT_THROWING_MODEL);
  params.setParam("device", "cpu");
  ASSERT_TRUE(loader.load("/fault_tracker", "ogr3mot/TrackerNodelet", remappings, {}));
  ros::NodeHandle nh;
  Inbox<ogr3mot::Track3DArray> tracks;
  Inbox<diagnostic_msgs::DiagnosticArray> diagnostics;
  ros::Subscriber sub =
      nh.subscribe("/fault_tracks", 20, &Inbox<ogr3mot::Track3DArray>::onMessage, &tracks);
  ros::Subscriber diag = nh.subscribe(
      "/diagnostics", 50, &Inbox<diagnostic_msgs::DiagnosticArray>::onMessage, &diagnostics);
  ros::Publisher pub = nh.advertise<ogr3mot::Detection3DArray>("/fault_detections", 10);
  ASSERT_TRUE(
      waitFor([&] { return pub.getNumSubscribers() > 0 && sub.getNumPublishers() > 0; }, 20.0));
  const ros::Time start = ros::Time::now();
  const auto send = [&](int k, int cars) {
    auto message = boost::make_shared<ogr3mot::Detection3DArray>();
    message->header.stamp = start + ros::Duration(0.5 * k);
    message->header.frame_id = "odom";
    for (int n = 0; n < cars; ++n) message->detections.push_back(car(10.0, 5.0 * n));
    pub.publish(message);
    ros::WallDuration(0.3).sleep();  // one at a time: no queue_full drops
  };
  send(0, 2);
  send(1, 2);
  ASSERT_TRUE(waitFor([&] { return tracks.size() == 2; }, 10.0));
  for (int k = 2; k < 5; ++k) send(k, 6);  // three failures in a row: no answers
  for (int k = 5; k < 9; ++k) send(k, 6);  // the heuristic answers them, and tracks the cars
  ASSERT_TRUE(waitFor([&] { return tracks.size() == 6; }, 10.0));
  EXPECT_EQ(tracks.all().back()->tracks.size(), 6u);
  // diagnostic_updater names the status after the process's node: this test's.
  const std::string status_name = ros::this_node::getName().substr(1) + ": tracker";
  const auto value = [&](const std::string& key) {
    const auto received = diagnostics.all();
    for (auto it = received.rbegin(); it != received.rend(); ++it) {
      for (const auto& status : (*it)->status) {
        if (status.name != status_name) continue;
        for (const auto& entry : status.values) {
          if (entry.key == key) return entry.value;
        }
      }
    }
    return std::string();
  };
  EXPECT_TRUE(waitFor(
      [&] { return value("dropped: tracker_error") == "3" && value("messages published") == "6"; },
      5.0));
  EXPECT_EQ(value("classifier"), "heuristic (fallback)");
  EXPECT_EQ(value("messages received"), "9");
  EXPECT_TRUE(loader.unload("/fault_tracker"));
}

}  // namespace

int main(int argc, char** argv) {
  return ogr3mot::test::runRosTests(argc, argv, "test_tracker_pipeline", 4);
}
