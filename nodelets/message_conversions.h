#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "messages.h"  // first: see messages.h
#include "ogr3mot/detection.h"
#include "ogr3mot/detection_validator.h"
#include "ogr3mot/track.h"

namespace ogr3mot::ros {

// Message -> core detection, moved into the tracking frame by fixed_from_sensor (position,
// heading and velocity). The label must name a tracked class; otherwise the result is
// kUnknownClass. Yaw is the heading of the box orientation about z in the tracking frame.
struct ConvertedDetection {
  std::optional<Detection> detection;
  std::optional<RejectReason> rejection;
};
ConvertedDetection toCoreDetection(
    const ogr3mot::Detection3D& message,
    const Eigen::Isometry3d& fixed_from_sensor = Eigen::Isometry3d::Identity());

// Core track -> message (box conventions of msg/Track3D.msg).
ogr3mot::Track3D toTrackMessage(const Track& track);

// A track message moved into another frame by target_from_source: position and heading
// (orientation), velocity and both covariances rotated (velocities stay over ground, in the
// target frame's axes).
ogr3mot::Track3D transformTrack(const ogr3mot::Track3D& track,
                                const Eigen::Isometry3d& target_from_source);

}  // namespace ogr3mot::ros
