#pragma once

#include <vision_msgs/Detection3DArray.h>

#include "adapter_counts.h"  // includes messages.h first: see messages.h
#include "label_map.h"

namespace ogr3mot::ros {

// vision_msgs/Detection3DArray (vision_msgs 0.0.x, ROS Noetic) for InputAdapter. Per detection
// the hypothesis with the highest score gives the class (its numeric id through the label map)
// and the score; the box is bbox (centre pose; size x = length along the box's heading, y =
// width, z = height); no velocity. A detection without hypotheses is dropped and counted.
struct VisionMsgsConverter {
  using Input = vision_msgs::Detection3DArray;
  static constexpr const char* kName = "vision_msgs adapter";
  static constexpr const char* kShippedLabels = "config/labels/vision_msgs.yaml";
  static void convert(const Input& input, const LabelMap& labels, AdapterCounts& counts,
                      ogr3mot::Detection3DArray& out);
};

}  // namespace ogr3mot::ros
