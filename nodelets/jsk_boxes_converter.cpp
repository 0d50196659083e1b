#include "jsk_boxes_converter.h"

#include "score_clamp.h"

namespace ogr3mot::ros {

void JskBoxesConverter::convert(const Input& input, const LabelMap& labels, AdapterCounts& counts,
                                ogr3mot::Detection3DArray& out) {
  out.detections.reserve(input.boxes.size());
  for (const jsk_recognition_msgs::BoundingBox& box : input.boxes) {
    const std::optional<ObjectClass> object_class =
        counts.classOf(labels, std::to_string(box.label));
    if (!object_class) continue;
    ogr3mot::Detection3D converted;
    converted.pose = box.pose;
    converted.size = box.dimensions;
    converted.has_velocity = false;
    converted.label = std::string(className(*object_class));
    converted.score = clampedScore(box.value, "value", counts);
    out.detections.push_back(std::move(converted));
  }
}

}  // namespace ogr3mot::ros
