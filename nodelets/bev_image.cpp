#include "bev_image.h"

#include <cv_bridge/cv_bridge.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>

#include "message_conversions.h"

namespace ogr3mot::ros {

namespace {

constexpr std::size_t kKeptMessages = 10;  // inputs waiting for the track message of their stamp

BevStyle styleFrom(::ros::NodeHandle& pnh) {
  BevStyle style;
  int size = style.width_px;
  double range = 50.0;
  int trail = static_cast<int>(style.trail_length);
  pnh.param("size", size, size);
  pnh.param("range", range, range);
  pnh.param("trail_length", trail, trail);
  style.width_px = style.height_px = std::max(64, size);
  style.metres_per_pixel = std::max(1.0, range) / (style.width_px / 2.0);
  style.trail_length = static_cast<std::size_t>(std::max(1, trail));
  return style;
}

template <typename Message>
void keep(std::deque<typename Message::ConstPtr>& queue,
          const typename Message::ConstPtr& message) {
  queue.push_back(message);
  while (queue.size() > kKeptMessages) queue.pop_front();
}

template <typename Message>
typename Message::ConstPtr withStamp(const std::deque<typename Message::ConstPtr>& queue,
                                     const ::ros::Time& stamp) {
  for (const auto& message : queue) {
    if (message->header.stamp == stamp) return message;
  }
  return nullptr;
}

BevBox boxOf(const ogr3mot::Track3D& track) {
  BevBox box;
  box.id = track.id;
  box.box.center = {track.pose.position.x, track.pose.position.y, track.pose.position.z};
  box.box.length = track.size.x;
  box.box.width = track.size.y;
  box.box.height = track.size.z;
  const auto& q = track.pose.orientation;
  box.box.yaw = yawOfQuaternion(q.w, q.x, q.y, q.z);
  box.object_class = classFromName(track.label).value_or(ObjectClass::kCar);
  return box;
}

}  // namespace

BevImage::BevImage(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : name_(pnh.getNamespace()), renderer_(styleFrom(pnh)), tf_listener_(tf_buffer_, nh) {
  image_publisher_ = nh.advertise<sensor_msgs::Image>("bev_image", 2);
  track_subscriber_ = nh.subscribe("tracks", 10, &BevImage::onTracks, this);
  detection_subscriber_ = nh.subscribe<ogr3mot::Detection3DArray>(
      "detections", 10, [this](const ogr3mot::Detection3DArray::ConstPtr& m) {
        keep<ogr3mot::Detection3DArray>(detections_, m);
      });
  ground_truth_subscriber_ = nh.subscribe<ogr3mot::Track3DArray>(
      "ground_truth", 10, [this](const ogr3mot::Track3DArray::ConstPtr& m) {
        keep<ogr3mot::Track3DArray>(ground_truth_, m);
      });
}

BevFrame BevImage::frameFor(const ogr3mot::Track3DArray& tracks) {
  BevFrame frame;
  for (const ogr3mot::Track3D& track : tracks.tracks) frame.tracks.push_back(boxOf(track));
  const auto detections = withStamp<ogr3mot::Detection3DArray>(detections_, tracks.header.stamp);
  if (detections) {
    try {
      const Eigen::Isometry3d fixed_from_sensor = tf2::transformToEigen(tf_buffer_.lookupTransform(
          tracks.header.frame_id, detections->header.frame_id, detections->header.stamp));
      frame.ego_position = fixed_from_sensor.translation().head<2>();
      const Eigen::Matrix3d r = fixed_from_sensor.rotation();
      frame.ego_yaw = std::atan2(r(1, 0), r(0, 0));
      for (const ogr3mot::Detection3D& d : detections->detections) {
        const ConvertedDetection converted = toCoreDetection(d, fixed_from_sensor);
        if (converted.detection)
          frame.detections.push_back(
              {converted.detection->box, converted.detection->object_class, 0});
      }
    } catch (const tf2::TransformException& error) {
      ROS_WARN_THROTTLE_NAMED(5.0, name_,
                              "%s: no transform for the detections (%s); drawing "
                              "tracks only",
                              name_.c_str(), error.what());
    }
  }
  if (const auto truth = withStamp<ogr3mot::Track3DArray>(ground_truth_, tracks.header.stamp)) {
    for (const ogr3mot::Track3D& box : truth->tracks) frame.ground_truth.push_back(boxOf(box));
  }
  char caption[96];
  std::snprintf(caption, sizeof caption, "%s  t = %.2f s", tracks.header.frame_id.c_str(),
                tracks.header.stamp.toSec());
  frame.caption = caption;
  return frame;
}

void BevImage::onTracks(const ogr3mot::Track3DArray::ConstPtr& tracks) {
  // Nobody looks: no tf lookups, conversions or drawing (trails start afresh for a new viewer).
  if (image_publisher_.getNumSubscribers() == 0) return;
  image_publisher_.publish(
      cv_bridge::CvImage(tracks->header, "bgr8", renderer_.render(frameFor(*tracks))).toImageMsg());
}

}  // namespace ogr3mot::ros
