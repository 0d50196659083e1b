#include "vision_msgs_adapter.h"

#include <algorithm>
#include <boost/make_shared.hpp>
#include <stdexcept>

namespace ogr3mot::ros {

namespace {
std::string requiredLabelMap(const ::ros::NodeHandle& pnh) {
  std::string path;
  if (!pnh.getParam("label_map", path) || path.empty()) {
    throw std::runtime_error(
        "~label_map is not set (a YAML label map, e.g. config/labels/vision_msgs.yaml)");
  }
  return path;
}
}  // namespace

VisionMsgsAdapter::VisionMsgsAdapter(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : nh_(nh), labels_(LabelMap::fromFile(requiredLabelMap(pnh))), diagnostics_(nh, pnh) {
  diagnostics_.setHardwareID("none");
  diagnostics_.add("vision_msgs adapter", this, &VisionMsgsAdapter::diagnose);
  publisher_ = nh_.advertise<ogr3mot::Detection3DArray>("detections_out", 10);
  subscriber_ = nh_.subscribe("detections_in", 10, &VisionMsgsAdapter::onDetections, this);
  diagnostics_timer_ = nh_.createTimer(
      ::ros::Duration(1.0), [this](const ::ros::TimerEvent&) { diagnostics_.force_update(); });
  ROS_INFO("ogr3mot vision_msgs adapter: %zu labels mapped", labels_.size());
}

void VisionMsgsAdapter::onDetections(const vision_msgs::Detection3DArray::ConstPtr& message) {
  std::unique_lock<std::mutex> lock(counts_mutex_);
  ++arrays_;
  auto converted = boost::make_shared<ogr3mot::Detection3DArray>();
  converted->header = message->header;
  converted->detections.reserve(message->detections.size());
  for (const vision_msgs::Detection3D& detection : message->detections) {
    if (detection.results.empty()) {
      ++no_hypothesis_;
      continue;
    }
    const auto best =
        std::max_element(detection.results.begin(), detection.results.end(),
                         [](const auto& a, const auto& b) { return a.score < b.score; });
    const std::string label = std::to_string(best->id);
    const LabelMap::Entry entry = labels_.lookup(label);
    if (entry.kind == LabelMap::Kind::kIgnored) {
      ++ignored_;
      continue;
    }
    if (entry.kind == LabelMap::Kind::kUnmapped) {
      countUnmapped(label);
      continue;
    }
    ogr3mot::Detection3D out;
    out.pose = detection.bbox.center;
    out.size = detection.bbox.size;
    out.has_velocity = false;
    out.label = std::string(className(entry.object_class));
    out.score =
        static_cast<float>(best->score);  // out of [0, 1]: the tracker rejects and counts it
    converted->detections.push_back(std::move(out));
  }
  forwarded_ += converted->detections.size();
  lock.unlock();
  publisher_.publish(boost::shared_ptr<const ogr3mot::Detection3DArray>(std::move(converted)));
}

void VisionMsgsAdapter::countUnmapped(const std::string& label) {
  if (unmapped_[label]++ == 0) {
    ROS_WARN(
        "ogr3mot vision_msgs adapter: label '%s' is not in the label map: its detections are "
        "dropped and counted (add it to the map, as a class or 'ignore')",
        label.c_str());
  }
}

void VisionMsgsAdapter::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(counts_mutex_);
  std::uint64_t unmapped = 0;
  std::string labels;
  for (const auto& [label, count] : unmapped_) {
    unmapped += count;
    labels += (labels.empty() ? "" : ", ") + label + ": " + std::to_string(count);
  }
  status.summary(unmapped > 0 ? diagnostic_msgs::DiagnosticStatus::WARN
                              : diagnostic_msgs::DiagnosticStatus::OK,
                 unmapped > 0 ? "detections with unmapped labels" : "ok");
  status.add("arrays", arrays_);
  status.add("detections forwarded", forwarded_);
  status.add("dropped: no hypothesis", no_hypothesis_);
  status.add("dropped: ignored label", ignored_);
  status.add("dropped: unmapped label", unmapped);
  status.add("unmapped labels", labels.empty() ? std::string("none") : labels);
}

}  // namespace ogr3mot::ros
