#pragma once

#include <jsk_recognition_msgs/BoundingBoxArray.h>

#include "adapter_counts.h"  // includes messages.h first: see messages.h
#include "label_map.h"

namespace ogr3mot::ros {

// jsk_recognition_msgs/BoundingBoxArray for InputAdapter. Per box: the class from `label` (its
// decimal text through the label map), the score from `value` (clamped to [0, 1] and counted when
// outside), pose and dimensions (x = length along the heading, y = width, z = height) as they
// are; no velocity.
struct JskBoxesConverter {
  using Input = jsk_recognition_msgs::BoundingBoxArray;
  static constexpr const char* kName = "jsk boxes adapter";
  static constexpr const char* kShippedLabels = "config/labels/jsk.yaml";
  static void convert(const Input& input, const LabelMap& labels, AdapterCounts& counts,
                      ogr3mot::Detection3DArray& out);
};

}  // namespace ogr3mot::ros
