// The jsk_recognition_msgs adapter nodelets in a real manager: the message types are the real
// package's (MD5), boxes in are converted field by field with what cannot be converted counted
// and logged, and tracks out carry class index and score.
#include <gtest/gtest.h>
#include <jsk_recognition_msgs/BoundingBoxArray.h>
#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <string>

#include "../../nodelets/messages.h"
#include "adapter_test_support.h"
#include "ros_test_support.h"

namespace {

using ogr3mot::test::latestStatus;
using ogr3mot::test::logged;
using ogr3mot::test::waitFor;

// jsk_recognition_msgs as released for ROS Noetic: the value in the roslisp code generated from
// the real package (jsk_recognition_msgs/msg/BoundingBoxArray.lisp in a public catkin devel
// space); genmsg computes the same from test/msgs/jsk_recognition_msgs.
constexpr const char* kNoeticBoundingBoxArrayMd5 = "c8f4a8bb1acd18ce778d183912bb472d";

jsk_recognition_msgs::BoundingBox box(double x, std::uint32_t label, float value) {
  jsk_recognition_msgs::BoundingBox b;
  b.pose = ogr3mot::test::yawedPose(x, 2.5, 0.8, 0.7);
  b.dimensions.x = 4.6;  // length
  b.dimensions.y = 1.9;
  b.dimensions.z = 1.55;
  b.label = label;
  b.value = value;
  return b;
}

}  // namespace

TEST(JskAdapters, MessageTypesAreTheNoeticPackages) {
  EXPECT_STREQ(ros::message_traits::MD5Sum<jsk_recognition_msgs::BoundingBoxArray>::value(),
               kNoeticBoundingBoxArrayMd5);
}

TEST(JskAdapters, BoxesInAreConvertedFieldByFieldAndWhatCannotBeIsCounted) {
  ogr3mot::test::InputAdapterProbe<jsk_recognition_msgs::BoundingBoxArray> probe("/jsk_boxes");
  ASSERT_TRUE(waitFor([&] { return probe.connected(); }, 30.0));

  auto message = boost::make_shared<jsk_recognition_msgs::BoundingBoxArray>();
  message->header.stamp = ros::Time(99.25);
  message->header.frame_id = "velodyne";
  message->boxes = {box(10.0, 1, 1.7F),   // car; a value above 1 is clamped
                    box(20.0, 2, 0.4F),   // pedestrian
                    box(30.0, 5, 0.9F),   // ignored by the map
                    box(40.0, 9, 0.9F)};  // not in the map
  probe.input.publish(message);

  ASSERT_TRUE(waitFor([&] { return !probe.converted.all().empty(); }, 10.0));
  const ogr3mot::Detection3DArray& result = *probe.converted.all().front();
  EXPECT_EQ(result.header.stamp, message->header.stamp);
  EXPECT_EQ(result.header.frame_id, "velodyne");
  ASSERT_EQ(result.detections.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(result.detections[i].pose, message->boxes[i].pose);
    EXPECT_EQ(result.detections[i].size, message->boxes[i].dimensions);
    EXPECT_FALSE(result.detections[i].has_velocity);
  }
  EXPECT_EQ(result.detections[0].label, "car");
  EXPECT_FLOAT_EQ(result.detections[0].score, 1.0F);
  EXPECT_EQ(result.detections[1].label, "pedestrian");
  EXPECT_FLOAT_EQ(result.detections[1].score, 0.4F);

  ASSERT_TRUE(waitFor(
      [&] { return latestStatus(probe.diagnostics, "jsk boxes adapter").count("arrays") > 0; },
      10.0));
  const auto counts = latestStatus(probe.diagnostics, "jsk boxes adapter");
  EXPECT_EQ(counts.at("detections forwarded"), "2");
  EXPECT_EQ(counts.at("changed: value clamped to [0, 1]"), "1");
  EXPECT_EQ(counts.at("dropped: ignored label"), "1");
  EXPECT_EQ(counts.at("unmapped labels"), "9: 1");
  EXPECT_TRUE(
      waitFor([&] { return logged(probe.log, "label '9' is not in the label map"); }, 10.0));
}

TEST(JskAdapters, TracksOutCarryClassIndexAndScore) {
  ogr3mot::test::TrackOutputProbe<jsk_recognition_msgs::BoundingBoxArray> probe("/track_boxes");
  const ogr3mot::Track3DArray::Ptr tracks = ogr3mot::test::walkerAndTruck("odom");
  const auto received = probe.roundTrip(tracks);
  ASSERT_TRUE(received);
  const jsk_recognition_msgs::BoundingBoxArray& result = *received;
  EXPECT_EQ(result.header.frame_id, "odom");
  EXPECT_EQ(result.header.stamp, tracks->header.stamp);
  ASSERT_EQ(result.boxes.size(), 2U);
  EXPECT_EQ(result.boxes[0].label, 4U);  // pedestrian (ogr3mot/object_class.h order)
  EXPECT_EQ(result.boxes[1].label, 6U);  // truck
  EXPECT_FLOAT_EQ(result.boxes[0].value, 0.65F);
  EXPECT_EQ(result.boxes[0].pose, tracks->tracks[0].pose);
  EXPECT_EQ(result.boxes[0].dimensions, tracks->tracks[0].size);
  EXPECT_EQ(result.boxes[0].header.frame_id, "odom");
}

int main(int argc, char** argv) {
  return ogr3mot::test::runRosTests(argc, argv, "test_jsk_adapters", 2);
}
