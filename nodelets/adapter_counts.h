#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "label_map.h"  // includes messages.h first: see messages.h

namespace ogr3mot::ros {

// What every input adapter counts and reports once a second in /diagnostics under `name`:
// arrays in, detections forwarded, detections dropped or changed by reason, and detections of
// labels missing from the label map, per label (each such label is also logged once with its
// text). Thread-safe: a manager may run an adapter's subscriber and this timer on two threads.
class AdapterCounts {
 public:
  AdapterCounts(::ros::NodeHandle& nh, ::ros::NodeHandle& pnh, std::string name);

  // The class of a detector label through the map; std::nullopt (and counted) when the map
  // ignores the label or does not know it.
  std::optional<ObjectClass> classOf(const LabelMap& labels, const std::string& label);
  void countArray(std::size_t forwarded);
  void count(const std::string& reason);  // e.g. "dropped: no hypothesis"

 private:
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  std::string name_;    // of the diagnostics status (the converter's)
  std::string logger_;  // the nodelet's name: logger and first word of every message
  diagnostic_updater::Updater diagnostics_;
  ::ros::Timer timer_;
  std::mutex mutex_;
  std::uint64_t arrays_ = 0;
  std::uint64_t forwarded_ = 0;
  std::map<std::string, std::uint64_t> reasons_;
  std::map<std::string, std::uint64_t> unmapped_;  // per detector label
};

}  // namespace ogr3mot::ros
