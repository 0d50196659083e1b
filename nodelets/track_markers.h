#pragma once

#include <geometry_msgs/Point.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <deque>
#include <map>

#include "messages.h"  // first: see messages.h

namespace ogr3mot::ros {

// Tracks (and detections) -> RViz markers. Per track: an oriented box coloured by id, a text with
// id / class / score, a velocity arrow and a trail of its last positions; all four are deleted
// when the track vanishes, so no ghost markers stay behind.
//   sub: tracks (ogr3mot/Track3DArray), detections (ogr3mot/Detection3DArray)
//   pub: track_markers, detection_markers (visualization_msgs/MarkerArray)
//   ~trail_length (int, 10)  positions kept per trail
class TrackMarkers {
 public:
  TrackMarkers(::ros::NodeHandle nh, ::ros::NodeHandle pnh);

  // Markers for one track message (exposed for tests); updates trails and the shown ids.
  visualization_msgs::MarkerArray::Ptr trackMarkers(const ogr3mot::Track3DArray& tracks);
  static visualization_msgs::MarkerArray::Ptr detectionMarkers(
      const ogr3mot::Detection3DArray& detections);

 private:
  void onTracks(const ogr3mot::Track3DArray::ConstPtr& tracks);
  void onDetections(const ogr3mot::Detection3DArray::ConstPtr& detections);

  std::size_t trail_length_ = 10;
  std::map<std::uint32_t, std::deque<geometry_msgs::Point>> trails_;  // shown tracks
  ::ros::Publisher track_publisher_;
  ::ros::Publisher detection_publisher_;
  ::ros::Subscriber track_subscriber_;
  ::ros::Subscriber detection_subscriber_;
};

}  // namespace ogr3mot::ros
