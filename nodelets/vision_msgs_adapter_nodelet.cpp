#include <pluginlib/class_list_macros.hpp>

#include "impl_nodelet.h"
#include "vision_msgs_adapter.h"

namespace ogr3mot::ros {
class VisionMsgsAdapterNodelet : public ImplNodelet<VisionMsgsAdapter> {};
}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::VisionMsgsAdapterNodelet, nodelet::Nodelet)
