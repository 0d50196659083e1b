#pragma once

// What the adapter rostests share: collecting messages of any type, an adapter's counts from
// /diagnostics, whether a line reached /rosout, and the probes and tracks of input and output
// adapter tests.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <boost/make_shared.hpp>
#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "../../nodelets/messages.h"
#include "ros_test_support.h"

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

// What a track output adapter test watches: its output on `output_topic`; tracks published on
// /tracks.
template <typename Output>
struct TrackOutputProbe {
  explicit TrackOutputProbe(const std::string& output_topic) {
    ::ros::NodeHandle nh;
    output = nh.subscribe(output_topic, 10, &decltype(received)::on, &received);
    input = nh.advertise<ogr3mot::Track3DArray>("/tracks", 10);
  }
  // The output for `tracks` once both ends are connected; nullptr if none came in time.
  typename Output::ConstPtr roundTrip(const ogr3mot::Track3DArray::ConstPtr& tracks) {
    if (!waitFor([&] { return input.getNumSubscribers() > 0 && output.getNumPublishers() > 0; },
                 30.0)) {
      return nullptr;
    }
    input.publish(tracks);
    if (!waitFor([&] { return !received.all().empty(); }, 10.0)) return nullptr;
    return received.all().front();
  }

  Received<Output> received;
  ::ros::Subscriber output;
  ::ros::Publisher input;
};

inline geometry_msgs::Pose yawedPose(double x, double y, double z, double yaw) {
  geometry_msgs::Pose p;
  p.position.x = x;
  p.position.y = y;
  p.position.z = z;
  p.orientation.z = std::sin(yaw / 2.0);
  p.orientation.w = std::cos(yaw / 2.0);
  return p;
}

// Two tracks in `frame` for the output adapters: a pedestrian (id 17, one detection so far, an
// unconfirmed tentative birth) and a truck (id 18, five, confirmed), length != width, yaw
// -1.2 rad, a non-zero velocity and covariance.
inline ogr3mot::Track3DArray::Ptr walkerAndTruck(const std::string& frame) {
  auto tracks = boost::make_shared<ogr3mot::Track3DArray>();
  tracks->header.stamp = ::ros::Time(7.5);
  tracks->header.frame_id = frame;
  ogr3mot::Track3D walker;
  walker.id = 17;
  walker.label = "pedestrian";
  walker.tracking_score = 0.65F;
  walker.pose = yawedPose(3.0, -3.5, 0.9, -1.2);
  walker.size.x = 0.8;
  walker.size.y = 0.6;
  walker.size.z = 1.75;
  walker.velocity.x = 1.1;
  walker.velocity.y = 0.4;
  walker.hits = 1;
  walker.confirmed = false;
  walker.position_covariance = {0.25, 0, 0, 0, 0.36, 0, 0, 0, 0.01};
  ogr3mot::Track3D truck = walker;
  truck.id = 18;
  truck.label = "truck";
  truck.tracking_score = 0.9F;
  truck.hits = 5;
  truck.confirmed = true;
  tracks->tracks = {walker, truck};
  return tracks;
}

}  // namespace ogr3mot::test
