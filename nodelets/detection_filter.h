#pragma once

#include <ros/ros.h>

#include <string>

#include "messages.h"  // first: see messages.h
#include "ogr3mot/detection_validator.h"

namespace ogr3mot::ros {

// Drops detections the tracker must not see (non-finite or non-positive boxes, scores outside
// [0, 1] or below ~min_score, unknown labels) and counts each by reason. An array with nothing to
// drop is forwarded as the same shared pointer, so inside one manager it costs no copy.
//   sub: detections_in (ogr3mot/Detection3DArray)   pub: detections_out (ogr3mot/Detection3DArray)
//   ~min_score (double, default 0.0)
class DetectionFilter {
 public:
  DetectionFilter(::ros::NodeHandle nh, ::ros::NodeHandle pnh);

  const RejectionCounter& rejections() const { return rejections_; }

 private:
  void onDetections(const ogr3mot::Detection3DArray::ConstPtr& message);

  ::ros::NodeHandle nh_;
  std::string name_;  // the nodelet's: logger and first word of every message
  DetectionValidator validator_;
  RejectionCounter rejections_;
  ::ros::Publisher publisher_;
  ::ros::Subscriber subscriber_;
};

}  // namespace ogr3mot::ros
