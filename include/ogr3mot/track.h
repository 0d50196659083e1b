#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "ogr3mot/box.h"
#include "ogr3mot/object_class.h"

namespace ogr3mot {

// What the tracker reports for one track after a step (a snapshot, not the filter itself).
struct Track {
  std::uint32_t id = 0;
  Box3D box;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  ObjectClass object_class = ObjectClass::kCar;
  double tracking_score = 0.0;
  double age = 0.0;                // seconds since birth
  double time_since_update = 0.0;  // seconds since the last matched detection
  std::uint32_t hits = 0;          // number of matched detections
  Eigen::Matrix3d position_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d velocity_covariance = Eigen::Matrix3d::Zero();
  // False for what is reported only so that score-ranked metrics see it (tentative births,
  // preliminary detections, residual chains): a planner acts on confirmed tracks only.
  bool confirmed = true;
};

}  // namespace ogr3mot
