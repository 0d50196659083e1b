#include "message_conversions.h"

#include <cmath>

namespace ogr3mot::ros {

ConvertedDetection toCoreDetection(const ogr3mot::Detection3D& message,
                                   const Eigen::Isometry3d& fixed_from_sensor) {
  const std::optional<ObjectClass> object_class = classFromName(message.label);
  if (!object_class) return {std::nullopt, RejectReason::kUnknownClass};
  const auto& p = message.pose.position;
  const auto& o = message.pose.orientation;
  const Eigen::Quaterniond sensor_rotation(fixed_from_sensor.linear());
  Detection detection;
  detection.box.center = fixed_from_sensor * Eigen::Vector3d(p.x, p.y, p.z);
  detection.box.length = message.size.x;
  detection.box.width = message.size.y;
  detection.box.height = message.size.z;
  // A NaN orientation gives a NaN yaw, which the validator rejects.
  const Eigen::Quaterniond q = sensor_rotation * Eigen::Quaterniond(o.w, o.x, o.y, o.z);
  detection.box.yaw = yawOfQuaternion(q.w(), q.x(), q.y(), q.z());
  detection.has_velocity = message.has_velocity;
  const Eigen::Vector3d velocity =
      fixed_from_sensor.linear() *
      Eigen::Vector3d(message.velocity.x, message.velocity.y, message.velocity.z);
  detection.velocity = velocity.head<2>();
  detection.object_class = *object_class;
  detection.score = message.score;
  return {detection, std::nullopt};
}

ogr3mot::Track3D toTrackMessage(const Track& track) {
  ogr3mot::Track3D message;
  message.id = track.id;
  message.pose.position.x = track.box.center.x();
  message.pose.position.y = track.box.center.y();
  message.pose.position.z = track.box.center.z();
  message.pose.orientation.w = std::cos(track.box.yaw / 2.0);
  message.pose.orientation.z = std::sin(track.box.yaw / 2.0);
  message.size.x = track.box.length;
  message.size.y = track.box.width;
  message.size.z = track.box.height;
  message.velocity.x = track.velocity.x();
  message.velocity.y = track.velocity.y();
  message.velocity.z = track.velocity.z();
  message.label = std::string(className(track.object_class));
  message.tracking_score = static_cast<float>(track.tracking_score);
  message.confirmed = track.confirmed;
  message.age = track.age;
  message.hits = track.hits;
  message.time_since_update = track.time_since_update;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      message.position_covariance[3 * r + c] = track.position_covariance(r, c);
      message.velocity_covariance[3 * r + c] = track.velocity_covariance(r, c);
    }
  }
  return message;
}

ogr3mot::Track3D transformTrack(const ogr3mot::Track3D& track,
                                const Eigen::Isometry3d& target_from_source) {
  ogr3mot::Track3D moved = track;
  const Eigen::Matrix3d rotation = target_from_source.rotation();
  const Eigen::Vector3d position =
      target_from_source *
      Eigen::Vector3d(track.pose.position.x, track.pose.position.y, track.pose.position.z);
  moved.pose.position.x = position.x();
  moved.pose.position.y = position.y();
  moved.pose.position.z = position.z();
  const Eigen::Quaterniond orientation =
      Eigen::Quaterniond(rotation) *
      Eigen::Quaterniond(track.pose.orientation.w, track.pose.orientation.x,
                         track.pose.orientation.y, track.pose.orientation.z);
  moved.pose.orientation.w = orientation.w();
  moved.pose.orientation.x = orientation.x();
  moved.pose.orientation.y = orientation.y();
  moved.pose.orientation.z = orientation.z();
  const Eigen::Vector3d velocity =
      rotation * Eigen::Vector3d(track.velocity.x, track.velocity.y, track.velocity.z);
  moved.velocity.x = velocity.x();
  moved.velocity.y = velocity.y();
  moved.velocity.z = velocity.z();
  const auto rotate = [&](const auto& in, auto& out) {
    const Eigen::Matrix3d covariance =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(in.data());
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(out.data()) =
        rotation * covariance * rotation.transpose();
  };
  rotate(track.position_covariance, moved.position_covariance);
  rotate(track.velocity_covariance, moved.velocity_covariance);
  return moved;
}

}  // namespace ogr3mot::ros
