#include "jsk_track_boxes.h"

#include "ogr3mot/object_class.h"

namespace ogr3mot::ros {

void JskTrackBoxes::convert(const ogr3mot::Track3DArray& tracks, Output& boxes) {
  boxes.header = tracks.header;
  boxes.boxes.reserve(tracks.tracks.size());
  for (const ogr3mot::Track3D& track : tracks.tracks) {
    jsk_recognition_msgs::BoundingBox box;
    box.header = tracks.header;
    box.pose = track.pose;
    box.dimensions = track.size;
    box.value = track.tracking_score;
    // The tracker publishes only the seven class names.
    box.label = static_cast<std::uint32_t>(
        classIndex(classFromName(track.label).value_or(ObjectClass::kCar)));
    boxes.boxes.push_back(std::move(box));
  }
}

}  // namespace ogr3mot::ros
