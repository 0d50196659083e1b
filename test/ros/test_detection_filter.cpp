// Proves the ROS plumbing: message generation, the nodelet plugin export (loaded by an external
// manager and by an in-process loader) and zero-copy publishing inside one process.
#include <gtest/gtest.h>
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <cmath>
#include <limits>
#include <mutex>

#include "ogr3mot/Detection3DArray.h"
#include "ros_test_support.h"

namespace {

using ogr3mot::test::waitFor;

ogr3mot::Detection3D detection(const std::string& label, double x, double score) {
  ogr3mot::Detection3D d;
  d.pose.position.x = x;
  d.pose.orientation.w = 1.0;
  d.size.x = 4.5;
  d.size.y = 1.9;
  d.size.z = 1.6;
  d.label = label;
  d.score = static_cast<float>(score);
  return d;
}

// Keeps the last message received on a topic.
class LastMessage {
 public:
  void onMessage(const ogr3mot::Detection3DArray::ConstPtr& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = message;
  }
  ogr3mot::Detection3DArray::ConstPtr get() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }

 private:
  std::mutex mutex_;
  ogr3mot::Detection3DArray::ConstPtr last_;
};

}  // namespace

TEST(DetectionFilterNodelet, ExternalManagerDropsBadDetectionsAndKeepsGoodOnes) {
  ros::NodeHandle nh;
  LastMessage received;
  ros::Subscriber sub =
      nh.subscribe("/filtered_detections", 10, &LastMessage::onMessage, &received);
  ros::Publisher pub = nh.advertise<ogr3mot::Detection3DArray>("/raw_detections", 10);
  ASSERT_TRUE(
      waitFor([&] { return pub.getNumSubscribers() > 0 && sub.getNumPublishers() > 0; }, 30.0));

  auto message = boost::make_shared<ogr3mot::Detection3DArray>();
  message->header.stamp = ros::Time(12.5);
  message->header.frame_id = "lidar";
  message->detections.push_back(detection("car", 5.0, 0.9));
  message->detections.push_back(detection("car", std::numeric_limits<double>::quiet_NaN(), 0.9));
  message->detections.push_back(detection("construction_vehicle", 7.0, 0.9));
  message->detections.push_back(detection("pedestrian", 8.0, 0.05));  // below ~min_score 0.1
  message->detections.push_back(detection("pedestrian", 9.0, 0.5));
  pub.publish(message);

  ASSERT_TRUE(waitFor([&] { return received.get() != nullptr; }, 10.0));
  const auto reply = received.get();
  EXPECT_EQ(reply->header.stamp, ros::Time(12.5));
  EXPECT_EQ(reply->header.frame_id, "lidar");
  ASSERT_EQ(reply->detections.size(), 2u);
  EXPECT_EQ(reply->detections[0].label, "car");
  EXPECT_DOUBLE_EQ(reply->detections[0].pose.position.x, 5.0);
  EXPECT_EQ(reply->detections[1].label, "pedestrian");
  EXPECT_DOUBLE_EQ(reply->detections[1].pose.position.x, 9.0);
}

TEST(DetectionFilterNodelet, InProcessCleanArrayIsForwardedWithoutACopy) {
  nodelet::Loader loader(false);
  nodelet::M_string remappings{{"detections_in", "/zc_in"}, {"detections_out", "/zc_out"}};
  ASSERT_TRUE(loader.load("/zero_copy_filter", "ogr3mot/DetectionFilterNodelet", remappings, {}));

  ros::NodeHandle nh;
  LastMessage received;
  ros::Subscriber sub = nh.subscribe("/zc_out", 10, &LastMessage::onMessage, &received);
  ros::Publisher pub = nh.advertise<ogr3mot::Detection3DArray>("/zc_in", 10);
  ASSERT_TRUE(
      waitFor([&] { return pub.getNumSubscribers() > 0 && sub.getNumPublishers() > 0; }, 30.0));

  auto message = boost::make_shared<ogr3mot::Detection3DArray>();
  message->detections.push_back(detection("bus", 20.0, 0.8));
  const ogr3mot::Detection3DArray::ConstPtr published = message;
  pub.publish(published);

  ASSERT_TRUE(waitFor([&] { return received.get() != nullptr; }, 10.0));
  EXPECT_EQ(received.get().get(), published.get()) << "the message was copied";
  EXPECT_TRUE(loader.unload("/zero_copy_filter"));
}

int main(int argc, char** argv) {
  return ogr3mot::test::runRosTests(argc, argv, "test_detection_filter", 2);
}
