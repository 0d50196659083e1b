#include <pluginlib/class_list_macros.hpp>

#include "impl_nodelet.h"
#include "input_adapter.h"
#include "vision_msgs_converter.h"

namespace ogr3mot::ros {
class VisionMsgsAdapterNodelet : public ImplNodelet<InputAdapter<VisionMsgsConverter>> {};
}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::VisionMsgsAdapterNodelet, nodelet::Nodelet)
