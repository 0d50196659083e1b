#include "vision_msgs_converter.h"

#include <algorithm>

namespace ogr3mot::ros {

void VisionMsgsConverter::convert(const Input& input, const LabelMap& labels, AdapterCounts& counts,
                                  ogr3mot::Detection3DArray& out) {
  out.detections.reserve(input.detections.size());
  for (const vision_msgs::Detection3D& detection : input.detections) {
    if (detection.results.empty()) {
      counts.count("dropped: no hypothesis");
      continue;
    }
    const auto best =
        std::max_element(detection.results.begin(), detection.results.end(),
                         [](const auto& a, const auto& b) { return a.score < b.score; });
    const std::optional<ObjectClass> object_class =
        counts.classOf(labels, std::to_string(best->id));
    if (!object_class) continue;
    ogr3mot::Detection3D converted;
    converted.pose = detection.bbox.center;
    converted.size = detection.bbox.size;
    converted.has_velocity = false;
    converted.label = std::string(className(*object_class));
    converted.score = static_cast<float>(best->score);  // out of [0, 1]: the tracker rejects it
    out.detections.push_back(std::move(converted));
  }
}

}  // namespace ogr3mot::ros
