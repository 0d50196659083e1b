#pragma once

#include <optional>

#include "ogr3mot/Detection3D.h"
#include "ogr3mot/detection.h"
#include "ogr3mot/detection_validator.h"

namespace ogr3mot::ros {

// Message -> core detection. The label must name a tracked class; otherwise the result is
// kUnknownClass. Yaw is the heading of pose.orientation about z.
struct ConvertedDetection {
  std::optional<Detection> detection;
  std::optional<RejectReason> rejection;
};
ConvertedDetection toCoreDetection(const ogr3mot::Detection3D& message);

}  // namespace ogr3mot::ros
