#pragma once

#include <cstdint>
#include <optional>

#include "ogr3mot/detection.h"

namespace ogr3mot::test {

inline Detection makeDetection(double x, double y, ObjectClass object_class = ObjectClass::kCar,
                               double score = 0.8, std::optional<std::int64_t> gt = std::nullopt) {
  Detection detection;
  detection.box.center = {x, y, 0.5};
  detection.box.width = 2.0;
  detection.box.length = 4.0;
  detection.box.height = 1.5;
  detection.box.yaw = 0.0;
  detection.object_class = object_class;
  detection.score = score;
  detection.gt_instance_id = gt;
  return detection;
}

inline Frame makeFrame(double timestamp, std::vector<Detection> detections) {
  Frame frame;
  frame.timestamp = timestamp;
  frame.detections = std::move(detections);
  return frame;
}

}  // namespace ogr3mot::test
