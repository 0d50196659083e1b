#pragma once

#include <Eigen/Core>

namespace ogr3mot {

// An upright 3D box in a z-up frame. Sizes follow nuScenes: width across the heading, length along
// it, height along z; yaw is the heading about z in radians.
struct Box3D {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double width = 0.0;
  double length = 0.0;
  double height = 0.0;
  double yaw = 0.0;
};

// Wraps an angle into [-pi, pi).
double wrapAngle(double angle);

// The heading about z of a rotation given as a quaternion (w, x, y, z): the yaw of messages and
// of nuScenes boxes.
double yawOfQuaternion(double w, double x, double y, double z);

}  // namespace ogr3mot
