#include <pluginlib/class_list_macros.hpp>

#include "autoware_objects_converter.h"
#include "autoware_track_objects.h"
#include "impl_nodelet.h"
#include "input_adapter.h"
#include "track_output.h"

namespace ogr3mot::ros {
class AutowareObjectsAdapterNodelet : public ImplNodelet<InputAdapter<AutowareObjectsConverter>> {};
class AutowareTrackObjectsNodelet : public ImplNodelet<TrackOutput<AutowareTrackObjects>> {};
}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::AutowareObjectsAdapterNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::AutowareTrackObjectsNodelet, nodelet::Nodelet)
