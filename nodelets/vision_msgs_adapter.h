#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <vision_msgs/Detection3DArray.h>

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include "label_map.h"
#include "messages.h"  // first among this package's headers: see messages.h

namespace ogr3mot::ros {

// vision_msgs/Detection3DArray (vision_msgs 0.0.x, ROS Noetic) -> ogr3mot/Detection3DArray,
// same header. Per detection the hypothesis with the highest score gives the class (its numeric
// id through the label map) and the score; the box is bbox (centre pose; size x = length along
// the box's heading, y = width, z = height); no velocity. A detection with no hypothesis, or
// whose label the map ignores, is dropped and counted; an unmapped label is dropped, counted
// per label and logged once per label with its text. Counts are in /diagnostics.
//   sub: detections_in (vision_msgs/Detection3DArray)   pub: detections_out
//   (ogr3mot/Detection3DArray) ~label_map (string, required): YAML label map
//   (config/labels/vision_msgs.yaml)
class VisionMsgsAdapter {
 public:
  VisionMsgsAdapter(::ros::NodeHandle nh, ::ros::NodeHandle pnh);

 private:
  void onDetections(const vision_msgs::Detection3DArray::ConstPtr& message);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  void countUnmapped(const std::string& label);

  ::ros::NodeHandle nh_;
  LabelMap labels_;
  ::ros::Publisher publisher_;
  ::ros::Subscriber subscriber_;
  diagnostic_updater::Updater diagnostics_;
  ::ros::Timer diagnostics_timer_;
  // The counts below: the manager may run the subscriber and the timer on different threads.
  std::mutex counts_mutex_;
  std::uint64_t arrays_ = 0;
  std::uint64_t forwarded_ = 0;
  std::uint64_t no_hypothesis_ = 0;
  std::uint64_t ignored_ = 0;
  std::map<std::string, std::uint64_t> unmapped_;  // per detector label
};

}  // namespace ogr3mot::ros
