// The autoware_msgs adapter nodelets in a real manager: the message type is Autoware.AI 1.14's
// (MD5), objects in are converted field by field with what cannot be converted counted and
// logged, and tracks out carry id, Autoware.AI label, score and velocity.
#include <autoware_msgs/DetectedObjectArray.h>
#include <gtest/gtest.h>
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

// genmsg's MD5 of the definitions in test/msgs/autoware_msgs (docs/ros.md says where they come
// from and how they were checked).
constexpr const char* kDetectedObjectArrayMd5 = "3fee024d571ebb62d96de11e8c58c154";

autoware_msgs::DetectedObject object(double x, const std::string& label, float score,
                                     bool velocity_reliable) {
  autoware_msgs::DetectedObject o;
  o.label = label;
  o.score = score;
  o.valid = true;
  o.pose = ogr3mot::test::yawedPose(x, -3.5, 0.9, 0.7);
  o.dimensions.x = 4.4;  // length
  o.dimensions.y = 1.8;
  o.dimensions.z = 1.5;
  o.velocity.linear.x = 6.5;
  o.velocity.linear.y = -1.25;
  o.velocity_reliable = velocity_reliable;
  return o;
}

}  // namespace

TEST(AutowareAdapters, MessageTypeIsAutowareAi114) {
  EXPECT_STREQ(ros::message_traits::MD5Sum<autoware_msgs::DetectedObjectArray>::value(),
               kDetectedObjectArrayMd5);
}

TEST(AutowareAdapters, ObjectsInAreConvertedFieldByFieldAndWhatCannotBeIsCounted) {
  ogr3mot::test::InputAdapterProbe<autoware_msgs::DetectedObjectArray> probe("/autoware_objects");
  ASSERT_TRUE(waitFor([&] { return probe.connected(); }, 30.0));

  auto message = boost::make_shared<autoware_msgs::DetectedObjectArray>();
  message->header.stamp = ros::Time(42.5);
  message->header.frame_id = "velodyne";
  autoware_msgs::DetectedObject filtered = object(50.0, "car", 0.9F, true);
  filtered.valid = false;
  message->objects = {object(10.0, "car", 0.8F, true),       // velocity reliable
                      object(20.0, "person", 1.3F, false),   // clamped, no velocity
                      object(30.0, "bus", 0.9F, true),       // ignored by the map
                      object(40.0, "tricycle", 0.9F, true),  // not in the map
                      filtered};                             // not valid
  probe.input.publish(message);

  ASSERT_TRUE(waitFor([&] { return !probe.converted.all().empty(); }, 10.0));
  const ogr3mot::Detection3DArray& result = *probe.converted.all().front();
  EXPECT_EQ(result.header.stamp, message->header.stamp);
  EXPECT_EQ(result.header.frame_id, "velodyne");
  ASSERT_EQ(result.detections.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(result.detections[i].pose, message->objects[i].pose);
    EXPECT_EQ(result.detections[i].size, message->objects[i].dimensions);
  }
  EXPECT_EQ(result.detections[0].label, "car");
  EXPECT_FLOAT_EQ(result.detections[0].score, 0.8F);
  EXPECT_TRUE(result.detections[0].has_velocity);
  EXPECT_EQ(result.detections[0].velocity, message->objects[0].velocity.linear);
  EXPECT_EQ(result.detections[1].label, "pedestrian");
  EXPECT_FLOAT_EQ(result.detections[1].score, 1.0F);
  EXPECT_FALSE(result.detections[1].has_velocity);
  EXPECT_EQ(result.detections[1].velocity, geometry_msgs::Vector3());

  ASSERT_TRUE(waitFor(
      [&] {
        return latestStatus(probe.diagnostics, "autoware objects adapter").count("arrays") > 0;
      },
      10.0));
  const auto counts = latestStatus(probe.diagnostics, "autoware objects adapter");
  EXPECT_EQ(counts.at("detections forwarded"), "2");
  EXPECT_EQ(counts.at("changed: score clamped to [0, 1]"), "1");
  EXPECT_EQ(counts.at("dropped: ignored label"), "1");
  EXPECT_EQ(counts.at("dropped: not valid"), "1");
  EXPECT_EQ(counts.at("unmapped labels"), "tricycle: 1");
  EXPECT_TRUE(
      waitFor([&] { return logged(probe.log, "label 'tricycle' is not in the label map"); }, 10.0));
}

TEST(AutowareAdapters, TracksOutCarryIdLabelScoreAndVelocity) {
  ogr3mot::test::TrackOutputProbe<autoware_msgs::DetectedObjectArray> probe("/track_objects");
  const ogr3mot::Track3DArray::Ptr tracks = ogr3mot::test::walkerAndTruck("map");
  const auto received = probe.roundTrip(tracks);
  ASSERT_TRUE(received);
  const autoware_msgs::DetectedObjectArray& result = *received;
  EXPECT_EQ(result.header.frame_id, "map");
  EXPECT_EQ(result.header.stamp, tracks->header.stamp);
  ASSERT_EQ(result.objects.size(), 2U);
  const ogr3mot::Track3D& walker = tracks->tracks[0];
  const autoware_msgs::DetectedObject& person = result.objects[0];
  EXPECT_EQ(person.header.frame_id, "map");
  EXPECT_EQ(person.id, 17U);
  EXPECT_EQ(person.label, "person");
  EXPECT_FLOAT_EQ(person.score, 0.65F);
  EXPECT_FALSE(person.valid);  // unconfirmed
  EXPECT_EQ(person.space_frame, "map");
  EXPECT_EQ(person.pose, walker.pose);
  EXPECT_EQ(person.dimensions, walker.size);
  EXPECT_DOUBLE_EQ(person.variance.x, 0.25);
  EXPECT_DOUBLE_EQ(person.variance.y, 0.36);
  EXPECT_DOUBLE_EQ(person.variance.z, 0.01);
  EXPECT_EQ(person.velocity.linear, walker.velocity);
  EXPECT_TRUE(person.pose_reliable);
  EXPECT_FALSE(person.velocity_reliable);  // one detection so far
  EXPECT_EQ(result.objects[1].label, "truck");
  EXPECT_EQ(result.objects[1].id, 18U);
  EXPECT_TRUE(result.objects[1].velocity_reliable);
  EXPECT_TRUE(result.objects[1].valid);
}

int main(int argc, char** argv) {
  return ogr3mot::test::runRosTests(argc, argv, "test_autoware_adapters", 2);
}
