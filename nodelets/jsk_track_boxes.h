#pragma once

#include <jsk_recognition_msgs/BoundingBoxArray.h>

#include "messages.h"  // first: see messages.h

namespace ogr3mot::ros {

// ogr3mot/Track3DArray -> jsk_recognition_msgs/BoundingBoxArray for TrackOutput (planners and
// jsk_rviz_plugins), the tracks' header on the array and every box: pose, dimensions = size,
// value = tracking score, label = the class index (bicycle 0, bus 1, car 2, motorcycle 3,
// pedestrian 4, trailer 5, truck 6; ogr3mot/object_class.h). The track id has no field here.
struct JskTrackBoxes {
  using Output = jsk_recognition_msgs::BoundingBoxArray;
  static constexpr const char* kTopic = "track_boxes";
  static void convert(const ogr3mot::Track3DArray& tracks, Output& boxes);
};

}  // namespace ogr3mot::ros
