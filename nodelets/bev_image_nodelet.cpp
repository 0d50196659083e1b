#include <pluginlib/class_list_macros.hpp>

#include "bev_image.h"
#include "impl_nodelet.h"

namespace ogr3mot::ros {
class BevImageNodelet : public ImplNodelet<BevImage> {};
}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::BevImageNodelet, nodelet::Nodelet)
