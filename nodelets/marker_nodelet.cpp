#include <pluginlib/class_list_macros.hpp>

#include "impl_nodelet.h"
#include "track_markers.h"

namespace ogr3mot::ros {
class MarkerNodelet : public ImplNodelet<TrackMarkers> {};
}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::MarkerNodelet, nodelet::Nodelet)
