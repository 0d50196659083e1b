#pragma once

#include <autoware_msgs/DetectedObjectArray.h>

#include "adapter_counts.h"  // includes messages.h first: see messages.h
#include "label_map.h"

namespace ogr3mot::ros {

// autoware_msgs/DetectedObjectArray (Autoware.AI 1.14) for InputAdapter. Per object: dropped
// (counted) when not `valid`; the class from the string `label` through the label map; the
// score from `score` (clamped to [0, 1] and counted when outside); pose and dimensions (x =
// length along the heading, y = width, z = height) as they are; the velocity from
// `velocity.linear` (in the header's frame) only when `velocity_reliable`.
struct AutowareObjectsConverter {
  using Input = autoware_msgs::DetectedObjectArray;
  static constexpr const char* kName = "autoware objects adapter";
  static constexpr const char* kShippedLabels = "config/labels/autoware.yaml";
  static void convert(const Input& input, const LabelMap& labels, AdapterCounts& counts,
                      ogr3mot::Detection3DArray& out);
};

}  // namespace ogr3mot::ros
