// The vision_msgs adapter nodelet in a real manager: its message types are the real package's
// (MD5), a detection is converted field by field, and what it cannot convert is counted and
// logged; and the label map's own checks.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <vision_msgs/Detection3DArray.h>

#include <boost/make_shared.hpp>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../nodelets/label_map.h"
#include "../../nodelets/messages.h"
#include "adapter_test_support.h"
#include "ros_test_support.h"

namespace {

using ogr3mot::test::latestStatus;
using ogr3mot::test::logged;
using ogr3mot::test::waitFor;

// vision_msgs 0.0.x as released for ROS Noetic. The value is in the roslisp code generated from
// the real package (devel/share/common-lisp/ros/vision_msgs/msg/Detection3DArray.lisp of the
// public repository youngsangc/foscar-international-student-car-competition-2023) and in the
// MD5 tests of roslibrust (roslibrust_codegen, "vision_msgs/Detection3DArray").
constexpr const char* kNoeticDetection3DArrayMd5 = "05c51d9aea1fb4cfdc8effb94f197b6f";

vision_msgs::ObjectHypothesisWithPose hypothesis(std::int64_t id, double score) {
  vision_msgs::ObjectHypothesisWithPose h;
  h.id = id;
  h.score = score;
  return h;
}

vision_msgs::Detection3D box(double x, double yaw,
                             std::vector<vision_msgs::ObjectHypothesisWithPose> results) {
  vision_msgs::Detection3D d;
  d.results = std::move(results);
  d.bbox.center.position.x = x;
  d.bbox.center.position.y = -3.25;
  d.bbox.center.position.z = 0.75;
  d.bbox.center.orientation.z = std::sin(yaw / 2.0);
  d.bbox.center.orientation.w = std::cos(yaw / 2.0);
  d.bbox.size.x = 4.6;  // length
  d.bbox.size.y = 1.9;  // width
  d.bbox.size.z = 1.55;
  return d;
}

}  // namespace

TEST(VisionMsgsAdapter, MessageTypesAreTheNoeticPackages) {
  EXPECT_STREQ(ros::message_traits::MD5Sum<vision_msgs::Detection3DArray>::value(),
               kNoeticDetection3DArrayMd5);
  EXPECT_STREQ(ros::message_traits::DataType<vision_msgs::Detection3DArray>::value(),
               "vision_msgs/Detection3DArray");
}

TEST(VisionMsgsAdapter, ConvertsFieldByFieldAndCountsWhatItCannot) {
  ogr3mot::test::InputAdapterProbe<vision_msgs::Detection3DArray> probe("/vision_detections");
  ASSERT_TRUE(waitFor([&] { return probe.connected(); }, 30.0));

  auto message = boost::make_shared<vision_msgs::Detection3DArray>();
  message->header.stamp = ros::Time(1234.5);
  message->header.frame_id = "lidar";
  // The best hypothesis (id 1, car) decides; yaw 0.7 rad, length != width.
  message->detections.push_back(box(12.5, 0.7, {hypothesis(2, 0.3), hypothesis(1, 0.8)}));
  message->detections.push_back(box(20.0, 0.0, {hypothesis(5, 0.9)}));  // ignored by the map
  message->detections.push_back(box(30.0, 0.0, {hypothesis(9, 0.9)}));  // not in the map
  message->detections.push_back(box(40.0, 0.0, {}));                    // no hypothesis
  probe.input.publish(message);

  ASSERT_TRUE(waitFor([&] { return !probe.converted.all().empty(); }, 10.0));
  const ogr3mot::Detection3DArray& result = *probe.converted.all().front();
  EXPECT_EQ(result.header.stamp, message->header.stamp);
  EXPECT_EQ(result.header.frame_id, "lidar");
  ASSERT_EQ(result.detections.size(), 1U);
  const ogr3mot::Detection3D& car = result.detections.front();
  const vision_msgs::Detection3D& source = message->detections.front();
  EXPECT_EQ(car.label, "car");
  EXPECT_FLOAT_EQ(car.score, 0.8F);
  EXPECT_EQ(car.pose, source.bbox.center);
  EXPECT_DOUBLE_EQ(car.size.x, 4.6);  // both: x = length along the heading, y = width
  EXPECT_DOUBLE_EQ(car.size.y, 1.9);
  EXPECT_DOUBLE_EQ(car.size.z, 1.55);
  EXPECT_FALSE(car.has_velocity);

  ASSERT_TRUE(waitFor(
      [&] { return latestStatus(probe.diagnostics, "vision_msgs adapter").count("arrays") > 0; },
      10.0));
  const auto counts = latestStatus(probe.diagnostics, "vision_msgs adapter");
  EXPECT_EQ(counts.at("detections forwarded"), "1");
  EXPECT_EQ(counts.at("dropped: ignored label"), "1");
  EXPECT_EQ(counts.at("dropped: unmapped label"), "1");
  EXPECT_EQ(counts.at("dropped: no hypothesis"), "1");
  EXPECT_EQ(counts.at("unmapped labels"), "9: 1");
  EXPECT_TRUE(waitFor([&] { return logged(probe.log, "label '9' is not in the label map"); }, 10.0))
      << "the unmapped label was not logged with its text";
}

TEST(LabelMap, RefusesWhatItCannotMean) {
  const std::string path = "/tmp/ogr3mot_test_label_map.yaml";
  const auto load = [&](const std::string& text) {
    std::ofstream(path) << text;
    return ogr3mot::ros::LabelMap::fromFile(path);
  };
  const ogr3mot::ros::LabelMap map = load("labels: {\"1\": car, \"4\": ignore}\n");
  EXPECT_EQ(map.lookup("1").kind, ogr3mot::ros::LabelMap::Kind::kClass);
  EXPECT_EQ(map.lookup("1").object_class, ogr3mot::ObjectClass::kCar);
  EXPECT_EQ(map.lookup("4").kind, ogr3mot::ros::LabelMap::Kind::kIgnored);
  EXPECT_EQ(map.lookup("7").kind, ogr3mot::ros::LabelMap::Kind::kUnmapped);
  EXPECT_THROW(load("labels: {\"1\": van}\n"), std::runtime_error);              // not a class
  EXPECT_THROW(load("classes: {\"1\": car}\n"), std::runtime_error);             // no labels map
  EXPECT_THROW(load("labels: {\"1\": car, \"1\": bus}\n"), std::runtime_error);  // twice
  EXPECT_THROW(ogr3mot::ros::LabelMap::fromFile("/nonexistent/labels.yaml"), std::runtime_error);
}

int main(int argc, char** argv) {
  return ogr3mot::test::runRosTests(argc, argv, "test_vision_msgs_adapter", 2);
}
