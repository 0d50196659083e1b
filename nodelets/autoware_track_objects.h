#pragma once

#include <autoware_msgs/DetectedObjectArray.h>

#include "messages.h"  // first: see messages.h

namespace ogr3mot::ros {

// ogr3mot/Track3DArray -> autoware_msgs/DetectedObjectArray for TrackOutput (Autoware.AI
// planners), the tracks' header on the array and every object: id = track id, label in
// Autoware.AI's words (pedestrian -> person, bicycle -> bike, motorcycle -> motorbike; the other
// classes by their ogr3mot names), score = tracking score, valid, space_frame = the header's
// frame, pose, dimensions = size, variance = the position covariance's diagonal,
// velocity.linear = the track's velocity; pose_reliable always, velocity_reliable once a second
// detection has updated the track (the first gives the detector's velocity or none).
struct AutowareTrackObjects {
  using Output = autoware_msgs::DetectedObjectArray;
  static constexpr const char* kTopic = "track_objects";
  static void convert(const ogr3mot::Track3DArray& tracks, Output& objects);
};

}  // namespace ogr3mot::ros
