#include "adapter_counts.h"

namespace ogr3mot::ros {

AdapterCounts::AdapterCounts(::ros::NodeHandle& nh, ::ros::NodeHandle& pnh, std::string name)
    : name_(std::move(name)), logger_(pnh.getNamespace()), diagnostics_(nh, pnh) {
  diagnostics_.setHardwareID("none");
  diagnostics_.add(name_, this, &AdapterCounts::diagnose);
  timer_ = nh.createTimer(::ros::Duration(1.0),
                          [this](const ::ros::TimerEvent&) { diagnostics_.force_update(); });
}

std::optional<ObjectClass> AdapterCounts::classOf(const LabelMap& labels,
                                                  const std::string& label) {
  const LabelMap::Entry entry = labels.lookup(label);
  if (entry.kind == LabelMap::Kind::kClass) return entry.object_class;
  std::lock_guard<std::mutex> lock(mutex_);
  if (entry.kind == LabelMap::Kind::kIgnored) {
    ++reasons_["dropped: ignored label"];
  } else if (unmapped_[label]++ == 0) {
    ROS_WARN_NAMED(logger_,
                   "%s: label '%s' is not in the label map: its detections are dropped and "
                   "counted (add it to the map, as a class or 'ignore')",
                   logger_.c_str(), label.c_str());
  }
  return std::nullopt;
}

void AdapterCounts::countArray(std::size_t forwarded) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++arrays_;
  forwarded_ += forwarded;
}

void AdapterCounts::count(const std::string& reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++reasons_[reason];
}

void AdapterCounts::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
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
  for (const auto& [reason, count] : reasons_) status.add(reason, count);
  status.add("dropped: unmapped label", unmapped);
  status.add("unmapped labels", labels.empty() ? std::string("none") : labels);
}

}  // namespace ogr3mot::ros
