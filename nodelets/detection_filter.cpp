#include "detection_filter.h"

#include <boost/make_shared.hpp>
#include <vector>

#include "message_conversions.h"

namespace ogr3mot::ros {

namespace {
DetectionValidatorConfig readValidatorConfig(const ::ros::NodeHandle& pnh) {
  DetectionValidatorConfig config;
  pnh.param("min_score", config.min_score, config.min_score);
  return config;
}
}  // namespace

DetectionFilter::DetectionFilter(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : nh_(nh), name_(pnh.getNamespace()), validator_(readValidatorConfig(pnh)) {
  publisher_ = nh_.advertise<ogr3mot::Detection3DArray>("detections_out", 10);
  subscriber_ = nh_.subscribe("detections_in", 10, &DetectionFilter::onDetections, this);
}

void DetectionFilter::onDetections(const ogr3mot::Detection3DArray::ConstPtr& message) {
  std::vector<bool> keep(message->detections.size(), true);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < message->detections.size(); ++i) {
    const ConvertedDetection converted = toCoreDetection(message->detections[i]);
    std::optional<RejectReason> reason = converted.rejection;
    if (!reason) reason = validator_.check(*converted.detection);
    if (reason) {
      rejections_.add(*reason);
      keep[i] = false;
      ++dropped;
    }
  }
  if (dropped == 0) {
    publisher_.publish(message);
    return;
  }
  ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: dropped %zu of %zu detections (%lu dropped in total)",
                          name_.c_str(), dropped, message->detections.size(),
                          static_cast<unsigned long>(rejections_.total()));
  auto filtered = boost::make_shared<ogr3mot::Detection3DArray>();
  filtered->header = message->header;
  filtered->detections.reserve(message->detections.size() - dropped);
  for (std::size_t i = 0; i < message->detections.size(); ++i) {
    if (keep[i]) filtered->detections.push_back(message->detections[i]);
  }
  publisher_.publish(boost::shared_ptr<const ogr3mot::Detection3DArray>(std::move(filtered)));
}

}  // namespace ogr3mot::ros
