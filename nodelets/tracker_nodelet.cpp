#include <pluginlib/class_list_macros.hpp>

#include "impl_nodelet.h"
#include "tracker_ros.h"

namespace ogr3mot::ros {
class TrackerNodelet : public ImplNodelet<TrackerRos> {};
}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::TrackerNodelet, nodelet::Nodelet)
