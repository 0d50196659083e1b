#pragma once

// What the adapter rostests share: collecting messages of any type, an adapter's counts from
// /diagnostics, and whether a line reached /rosout.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "../../nodelets/messages.h"

namespace ogr3mot::test {

template <typename Message>
class Received {
 public:
  void on(const typename Message::ConstPtr& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.push_back(message);
  }
  std::vector<typename Message::ConstPtr> all() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }

 private:
  std::mutex mutex_;
  std::vector<typename Message::ConstPtr> messages_;
};

// The latest key/values of the diagnostic status whose name contains `name`.
inline std::map<std::string, std::string> latestStatus(
    Received<diagnostic_msgs::DiagnosticArray>& diagnostics, const std::string& name) {
  std::map<std::string, std::string> values;
  for (const auto& array : diagnostics.all()) {
    for (const auto& status : array->status) {
      if (status.name.find(name) == std::string::npos) continue;
      values.clear();
      for (const auto& value : status.values) values[value.key] = value.value;
    }
  }
  return values;
}

inline bool logged(Received<rosgraph_msgs::Log>& log, const std::string& text) {
  for (const auto& line : log.all()) {
    if (line->msg.find(text) != std::string::npos) return true;
  }
  return false;
}

// What an input adapter test watches: the converted detections on /ogr3mot_detections, the
// adapter's diagnostics and /rosout; input published on `input_topic`.
template <typename Input>
struct InputAdapterProbe {
  explicit InputAdapterProbe(const std::string& input_topic) {
    ::ros::NodeHandle nh;
    output = nh.subscribe("/ogr3mot_detections", 10, &decltype(converted)::on, &converted);
    diagnostics_sub = nh.subscribe("/diagnostics", 100, &decltype(diagnostics)::on, &diagnostics);
    rosout = nh.subscribe("/rosout", 100, &decltype(log)::on, &log);
    input = nh.advertise<Input>(input_topic, 10);
  }
  bool connected() const { return input.getNumSubscribers() > 0 && output.getNumPublishers() > 0; }

  Received<ogr3mot::Detection3DArray> converted;
  Received<diagnostic_msgs::DiagnosticArray> diagnostics;
  Received<rosgraph_msgs::Log> log;
  ::ros::Subscriber output, diagnostics_sub, rosout;
  ::ros::Publisher input;
};

}  // namespace ogr3mot::test
