#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <message_filters/subscriber.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_listener.h>

#include <boost/thread/recursive_mutex.hpp>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "messages.h"  // first: see messages.h
#include "ogr3mot/pipeline_config.h"
#include "ogr3mot/tracker.h"
#include "ros_log_sink.h"

namespace ogr3mot::ros {

// The online tracker on ROS: detections (any frame) -> tf2 into the fixed frame -> core Tracker
// -> tracks, published as shared pointers to const messages (zero-copy inside a manager).
//   sub: detections (ogr3mot/Detection3DArray)      pub: tracks (ogr3mot/Track3DArray)
//   srv: ~reset (std_srvs/Trigger)                   diagnostics through diagnostic_updater
// Ready: the first diagnostics report (about 1 s after start) comes after the subscription.
//   ~config_file   pipeline YAML (default: <package>/config/tracker.yaml; docs/parameters.md)
//   ~classifier, ~model_path, ~device   override the YAML's keys of the same name
//   ~fixed_frame (odom)    tracking frame; detections already in it pass unchanged
//   ~tf_timeout (0.2 s)    how long (wall time) detections may wait for their transform
//   ~tf_queue_size (5)     detections waiting for their transform; the oldest is dropped beyond
//   ~deadline (0.1 s)      end-to-end latency budget reported by the diagnostics
//   ~input_timeout (1 s)   diagnostics WARN when no detections arrived for this long (wall
//                          time) after the first
//   ~publish_unconfirmed (false)  also publish boxes the core reports only for ranking
//                          (Track::confirmed false); counted as withheld when off
//   ~output_frame ("")     when set: the tracks also on local_tracks in this frame (e.g.
//                          base_link), at the input stamp, for planners
// Detection stamps more than a minute from the ROS clock (a bag played without sim time) get
// one warning that says what to do.
//   dynamic_reconfigure (cfg/TrackerTuning.cfg): node/edge thresholds, min score and termination
//   time, starting from the YAML's values, applied by the worker between two frames.
// Every input message yields one output message or one counted drop reason. Work runs on its own
// thread behind a queue of one: when tracking is slower than the input, the waiting message is
// replaced by the newer one and counted as dropped. A frame whose tracking throws (a model error,
// CUDA out of memory, ...) is dropped as `tracker_error`, the tracker is reset and goes on; after
// kMaxConsecutiveErrors such frames in a row the heuristic classifier takes over (diagnostics
// ERROR), so a model that always throws cannot reset every frame.
class TrackerRos {
 public:
  TrackerRos(::ros::NodeHandle nh, ::ros::NodeHandle pnh);
  ~TrackerRos();
  static constexpr int kMaxConsecutiveErrors = 3;
  TrackerRos(const TrackerRos&) = delete;
  TrackerRos& operator=(const TrackerRos&) = delete;

 private:
  void onArrival(const ogr3mot::Detection3DArray::ConstPtr& message);
  void warnOnClockMismatch(const ::ros::Time& stamp);
  void onDetections(const ogr3mot::Detection3DArray::ConstPtr& message);
  void expireWaiting();
  void onTransformFailure(const ogr3mot::Detection3DArray::ConstPtr& message,
                          tf2_ros::FilterFailureReason reason);
  void workerLoop();
  void process(const ogr3mot::Detection3DArray::ConstPtr& message);
  bool onReset(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  void produceDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& status);
  void countDrop(const std::string& reason);
  void track(const ogr3mot::Detection3DArray::ConstPtr& message,
             const Eigen::Isometry3d& fixed_from_sensor);
  void onTrackerError(const std::string& what);
  void publishInOutputFrame(const ogr3mot::Track3DArray& tracks);
  void onReconfigure(const ogr3mot::TrackerTuningConfig& request);
  void applyTuning(const LiveTuning& tuning);
  void stopCallbacks();

  ::ros::NodeHandle nh_;
  ::ros::NodeHandle pnh_;
  std::string fixed_frame_;
  std::string output_frame_;  // "" : no local_tracks
  double deadline_s_ = 0.1;
  double tf_timeout_s_ = 0.2;
  double input_timeout_s_ = 1.0;
  bool publish_unconfirmed_ = false;
  // The nodelet's name (its private namespace; the node's in the plain node): the logger of
  // every message, and its first word.
  std::string name_;
  RosLogSink log_;
  PipelineConfig config_;             // kept for the heuristic fallback
  std::unique_ptr<Tracker> tracker_;  // used by the worker thread only
  int consecutive_errors_ = 0;        // worker thread only

  // Guarded by mutex_: the queue of one, the reset request and all statistics. Declared before
  // every ROS handle whose callbacks use them, so they outlive those callbacks.
  std::mutex mutex_;
  std::condition_variable wake_;
  ogr3mot::Detection3DArray::ConstPtr pending_;
  // Messages waiting in the tf filter, by address, with their arrival time: a message not passed
  // or failed within tf_timeout is dropped here and ignored if the filter releases it later.
  std::map<const void*, ::ros::WallTime> waiting_;
  bool stop_ = false;
  bool reset_requested_ = false;
  std::optional<LiveTuning> pending_tuning_;  // from dynamic_reconfigure, for the next frame
  LiveTuning tuning_;                         // in force (diagnostics)
  std::uint64_t received_ = 0;
  ::ros::WallTime last_arrival_;        // of the newest detections message
  bool clock_mismatch_warned_ = false;  // stamps far from the ROS clock: warned once
  std::uint64_t service_resets_ = 0;    // ~reset calls
  std::uint64_t published_ = 0;
  std::uint64_t unconfirmed_withheld_ = 0;  // boxes kept off `tracks` (publish_unconfirmed off)
  std::map<std::string, std::uint64_t> drops_;
  RejectionCounter rejected_labels_;
  TrackerCounters tracker_counters_;
  StageTimes stage_times_;
  std::size_t active_tracks_ = 0;
  // Wall time from a message's conversion to its tracks' publication, of published frames.
  double processing_s_sum_ = 0.0;
  double max_processing_s_ = 0.0;
  double last_latency_s_ = 0.0;
  double max_latency_s_ = 0.0;
  std::uint64_t deadline_misses_ = 0;
  std::uint64_t local_tracks_failed_ = 0;  // no transform into ~output_frame at the stamp
  std::uint64_t received_at_last_report_ = 0;
  ::ros::WallTime last_report_ = ::ros::WallTime::now();
  std::string last_error_;            // what the last failed frame threw ("" after a good frame)
  bool classifier_fallback_ = false;  // the configured classifier failed: heuristic running
  std::string weights_digest_;        // of the running classifier ("" : none)
  std::string device_in_use_;         // of the running classifier ("cpu" after a cuda fallback)

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  message_filters::Subscriber<ogr3mot::Detection3DArray> subscriber_;
  std::unique_ptr<tf2_ros::MessageFilter<ogr3mot::Detection3DArray>> tf_filter_;
  ::ros::Publisher publisher_;
  ::ros::Publisher local_publisher_;
  ::ros::ServiceServer reset_service_;
  diagnostic_updater::Updater diagnostics_;
  ::ros::Timer diagnostics_timer_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<ogr3mot::TrackerTuningConfig>> reconfigure_;
  ::ros::WallTimer expiry_timer_;

  std::thread worker_;  // last: starts after everything it uses exists
};

}  // namespace ogr3mot::ros
