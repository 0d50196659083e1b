#include "autoware_objects_converter.h"

#include "score_clamp.h"

namespace ogr3mot::ros {

void AutowareObjectsConverter::convert(const Input& input, const LabelMap& labels,
                                       AdapterCounts& counts, ogr3mot::Detection3DArray& out) {
  out.detections.reserve(input.objects.size());
  for (const autoware_msgs::DetectedObject& object : input.objects) {
    if (!object.valid) {
      counts.count("dropped: not valid");
      continue;
    }
    const std::optional<ObjectClass> object_class = counts.classOf(labels, object.label);
    if (!object_class) continue;
    ogr3mot::Detection3D converted;
    converted.pose = object.pose;
    converted.size = object.dimensions;
    converted.has_velocity = object.velocity_reliable;
    if (object.velocity_reliable) converted.velocity = object.velocity.linear;
    converted.label = std::string(className(*object_class));
    converted.score = clampedScore(object.score, "score", counts);
    out.detections.push_back(std::move(converted));
  }
}

}  // namespace ogr3mot::ros
