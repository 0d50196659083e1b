#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "ogr3mot/box.h"
#include "ogr3mot/object_class.h"

namespace ogr3mot {

// One detector output in the tracking (world) frame.
struct Detection {
  Box3D box;
  // Planar velocity (m/s) in the tracking frame; meaningful only when has_velocity is true
  // (PointRCNN on KITTI gives none).
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  bool has_velocity = false;
  ObjectClass object_class = ObjectClass::kCar;
  // Detector confidence in [0, 1].
  double score = 0.0;
  // Ground-truth instance this detection was matched to, where known (training and oracle only).
  std::optional<std::int64_t> gt_instance_id;
};

// All detections of one sensor sweep, already transformed into the tracking frame.
struct Frame {
  double timestamp = 0.0;  // seconds
  // world <- ego at this timestamp; the ego position gives the detection-to-ego distance feature.
  Eigen::Isometry3d ego_pose = Eigen::Isometry3d::Identity();
  std::vector<Detection> detections;
};

}  // namespace ogr3mot
