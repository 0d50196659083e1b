#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "ogr3mot/detection.h"
#include "ogr3mot/graph_builder.h"
#include "ogr3mot/log_sink.h"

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

class NullSink : public LogSink {
 public:
  void log(LogLevel /*level*/, const std::string& /*message*/) override {}
};

// Gates of cars and pedestrians for the tests of residual tracks and id continuity.
inline std::array<ClassGate, kNumObjectClasses> carAndPedestrianGates() {
  std::array<ClassGate, kNumObjectClasses> gates{};
  gates[classIndex(ObjectClass::kCar)] = {20.0, 2.0, 4.0};        // reach at 0.1 s: 4 m
  gates[classIndex(ObjectClass::kPedestrian)] = {3.0, 1.0, 1.5};  // reach at 0.1 s: 1.3 m
  return gates;
}

}  // namespace ogr3mot::test
