#include <pluginlib/class_list_macros.hpp>

#include "impl_nodelet.h"
#include "input_adapter.h"
#include "jsk_boxes_converter.h"
#include "jsk_track_boxes.h"
#include "track_output.h"

namespace ogr3mot::ros {
class JskBoxesAdapterNodelet : public ImplNodelet<InputAdapter<JskBoxesConverter>> {};
class JskTrackBoxesNodelet : public ImplNodelet<TrackOutput<JskTrackBoxes>> {};
}  // namespace ogr3mot::ros

PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::JskBoxesAdapterNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(ogr3mot::ros::JskTrackBoxesNodelet, nodelet::Nodelet)
