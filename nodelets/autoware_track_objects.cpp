#include "autoware_track_objects.h"

#include <string>

namespace ogr3mot::ros {

namespace {

std::string autowareLabel(const std::string& ogr3mot_class) {
  if (ogr3mot_class == "pedestrian") return "person";
  if (ogr3mot_class == "bicycle") return "bike";
  if (ogr3mot_class == "motorcycle") return "motorbike";
  return ogr3mot_class;
}

}  // namespace

void AutowareTrackObjects::convert(const ogr3mot::Track3DArray& tracks, Output& objects) {
  objects.header = tracks.header;
  objects.objects.reserve(tracks.tracks.size());
  for (const ogr3mot::Track3D& track : tracks.tracks) {
    autoware_msgs::DetectedObject object;
    object.header = tracks.header;
    object.id = track.id;
    object.label = autowareLabel(track.label);
    object.score = track.tracking_score;
    object.valid = track.confirmed;
    object.space_frame = tracks.header.frame_id;
    object.pose = track.pose;
    object.dimensions = track.size;
    object.variance.x = track.position_covariance[0];
    object.variance.y = track.position_covariance[4];
    object.variance.z = track.position_covariance[8];
    object.velocity.linear = track.velocity;
    object.pose_reliable = true;
    object.velocity_reliable = track.hits >= 2;
    objects.objects.push_back(std::move(object));
  }
}

}  // namespace ogr3mot::ros
