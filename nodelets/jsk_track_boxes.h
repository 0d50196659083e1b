#pragma once

#include <jsk_recognition_msgs/BoundingBoxArray.h>
#include <ros/ros.h>

#include "messages.h"  // first: see messages.h

namespace ogr3mot::ros {

// ogr3mot/Track3DArray -> jsk_recognition_msgs/BoundingBoxArray for planners and
// jsk_rviz_plugins, the tracks' header on the array and every box: pose, dimensions = size,
// value = tracking score, label = the class index (bicycle 0, bus 1, car 2, motorcycle 3,
// pedestrian 4, trailer 5, truck 6; ogr3mot/object_class.h). The track id has no field here.
//   sub: tracks (ogr3mot/Track3DArray)   pub: track_boxes (jsk_recognition_msgs/BoundingBoxArray)
class JskTrackBoxes {
 public:
  JskTrackBoxes(::ros::NodeHandle nh, ::ros::NodeHandle pnh);

 private:
  void onTracks(const ogr3mot::Track3DArray::ConstPtr& tracks);

  ::ros::NodeHandle nh_;
  ::ros::Publisher publisher_;
  ::ros::Subscriber subscriber_;
};

}  // namespace ogr3mot::ros
