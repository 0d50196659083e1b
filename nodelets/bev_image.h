#pragma once

#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <string>

#include "messages.h"  // first: see messages.h
#include "ogr3mot/bev_renderer.h"

namespace ogr3mot::ros {

// Tracks, their input detections and (when published) ground truth -> a bird's-eye
// sensor_msgs/Image, drawn by the core's BevRenderer around the sensor's pose in the fixed frame.
// Each track message is drawn with the detections and ground truth of the same stamp.
//   sub: tracks (ogr3mot/Track3DArray, fixed frame), detections (ogr3mot/Detection3DArray),
//        ground_truth (ogr3mot/Track3DArray, fixed frame; optional)
//   pub: bev_image (sensor_msgs/Image, bgr8)
//   ~size (int, 800) px, ~range (double, 50) m from centre to edge, ~trail_length (int, 30)
class BevImage {
 public:
  BevImage(::ros::NodeHandle nh, ::ros::NodeHandle pnh);

  // The view of one track message (exposed for tests).
  BevFrame frameFor(const ogr3mot::Track3DArray& tracks);

 private:
  void onTracks(const ogr3mot::Track3DArray::ConstPtr& tracks);

  std::string name_;  // the nodelet's: logger and first word of every message
  BevRenderer renderer_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::deque<ogr3mot::Detection3DArray::ConstPtr> detections_;  // newest last, a few kept
  std::deque<ogr3mot::Track3DArray::ConstPtr> ground_truth_;
  ::ros::Publisher image_publisher_;
  ::ros::Subscriber track_subscriber_;
  ::ros::Subscriber detection_subscriber_;
  ::ros::Subscriber ground_truth_subscriber_;
};

}  // namespace ogr3mot::ros
