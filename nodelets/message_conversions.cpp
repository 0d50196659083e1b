#include "message_conversions.h"

#include <cmath>

namespace ogr3mot::ros {

namespace {
double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
}  // namespace

ConvertedDetection toCoreDetection(const ogr3mot::Detection3D& message) {
  const std::optional<ObjectClass> object_class = classFromName(message.label);
  if (!object_class) return {std::nullopt, RejectReason::kUnknownClass};
  Detection detection;
  detection.box.center = {message.pose.position.x, message.pose.position.y,
                          message.pose.position.z};
  detection.box.length = message.size.x;
  detection.box.width = message.size.y;
  detection.box.height = message.size.z;
  detection.box.yaw = yawOf(message.pose.orientation);
  detection.has_velocity = message.has_velocity;
  detection.velocity = {message.velocity.x, message.velocity.y};
  detection.object_class = *object_class;
  detection.score = message.score;
  return {detection, std::nullopt};
}

}  // namespace ogr3mot::ros
