#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "detection_filter.h"

namespace ogr3mot::ros {

class DetectionFilterNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    filter_ = std::make_unique<DetectionFilter>(getNodeHandle(), getPrivateNodeHandle());
  }
  std::unique_ptr<DetectionFilter> filter_;
};

}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::DetectionFilterNodelet, nodelet::Nodelet)
