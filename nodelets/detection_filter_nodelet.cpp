#include <pluginlib/class_list_macros.hpp>

#include "detection_filter.h"
#include "impl_nodelet.h"

namespace ogr3mot::ros {
class DetectionFilterNodelet : public ImplNodelet<DetectionFilter> {};
}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::DetectionFilterNodelet, nodelet::Nodelet)
