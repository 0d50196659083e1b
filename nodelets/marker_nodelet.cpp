#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "track_markers.h"

namespace ogr3mot::ros {

class MarkerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    markers_ = std::make_unique<TrackMarkers>(getNodeHandle(), getPrivateNodeHandle());
  }
  std::unique_ptr<TrackMarkers> markers_;
};

}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::MarkerNodelet, nodelet::Nodelet)
