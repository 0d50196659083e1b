#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "tracker_ros.h"

namespace ogr3mot::ros {

class TrackerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    tracker_ = std::make_unique<TrackerRos>(getNodeHandle(), getPrivateNodeHandle());
  }
  std::unique_ptr<TrackerRos> tracker_;
};

}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::TrackerNodelet, nodelet::Nodelet)
