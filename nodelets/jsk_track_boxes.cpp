#include "jsk_track_boxes.h"

#include <boost/make_shared.hpp>

#include "ogr3mot/object_class.h"

namespace ogr3mot::ros {

JskTrackBoxes::JskTrackBoxes(::ros::NodeHandle nh, ::ros::NodeHandle /*pnh*/) : nh_(nh) {
  publisher_ = nh_.advertise<jsk_recognition_msgs::BoundingBoxArray>("track_boxes", 10);
  subscriber_ = nh_.subscribe("tracks", 10, &JskTrackBoxes::onTracks, this);
}

void JskTrackBoxes::onTracks(const ogr3mot::Track3DArray::ConstPtr& tracks) {
  auto boxes = boost::make_shared<jsk_recognition_msgs::BoundingBoxArray>();
  boxes->header = tracks->header;
  boxes->boxes.reserve(tracks->tracks.size());
  for (const ogr3mot::Track3D& track : tracks->tracks) {
    jsk_recognition_msgs::BoundingBox box;
    box.header = tracks->header;
    box.pose = track.pose;
    box.dimensions = track.size;
    box.value = track.tracking_score;
    // The tracker publishes only the seven class names.
    box.label = static_cast<std::uint32_t>(
        classIndex(classFromName(track.label).value_or(ObjectClass::kCar)));
    boxes->boxes.push_back(std::move(box));
  }
  publisher_.publish(
      boost::shared_ptr<const jsk_recognition_msgs::BoundingBoxArray>(std::move(boxes)));
}

}  // namespace ogr3mot::ros
