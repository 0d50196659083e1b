#include "tracker_ros.h"

#include <malloc.h>
#include <ros/package.h>
#include <tf2_eigen/tf2_eigen.h>

#include <boost/make_shared.hpp>
#include <cmath>

#include "message_conversions.h"
#include "ogr3mot/pipeline_classifier.h"
#include "ogr3mot/pipeline_config.h"

namespace ogr3mot::ros {

namespace {

// Detection stamps this far from the ROS clock mean a bag replayed without simulated time or a
// detector clock that is not synchronised: latencies and tf lookups are wrong, so say it once.
constexpr double kClockMismatchS = 60.0;

PipelineConfig readPipelineConfig(const ::ros::NodeHandle& pnh) {
  std::string config_file;
  pnh.param<std::string>("config_file", config_file,
                         ::ros::package::getPath("ogr3mot") + "/config/tracker.yaml");
  PipelineConfig config = loadPipelineConfig(config_file);
  pnh.param("classifier", config.classifier, config.classifier);
  pnh.param("model_path", config.model_path, config.model_path);
  pnh.param("device", config.device, config.device);
  if (config.classifier == "oracle") {
    throw ConfigError("classifier 'oracle' needs ground-truth ids, which messages do not carry");
  }
  return config;
}

}  // namespace

TrackerRos::TrackerRos(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), name_(pnh.getNamespace()), log_(name_), tf_listener_(tf_buffer_, nh) {
  pnh_.param<std::string>("fixed_frame", fixed_frame_, "odom");
  pnh_.param<std::string>("output_frame", output_frame_, "");
  if (output_frame_ == fixed_frame_) output_frame_.clear();  // tracks is already in it
  pnh_.param("deadline", deadline_s_, deadline_s_);
  int tf_queue_size = 5;
  pnh_.param("tf_queue_size", tf_queue_size, tf_queue_size);
  pnh_.param("tf_timeout", tf_timeout_s_, tf_timeout_s_);
  pnh_.param("input_timeout", input_timeout_s_, input_timeout_s_);
  pnh_.param("publish_unconfirmed", publish_unconfirmed_, publish_unconfirmed_);

  config_ = readPipelineConfig(pnh_);
  tracker_ =
      std::make_unique<Tracker>(config_.tracker, makePipelineClassifier(config_, log_), log_);
  device_in_use_ = tracker_->classifierDevice();
  ROS_INFO_NAMED(name_, "%s: classifier %s on %s, fixed frame '%s', T = %zu", name_.c_str(),
                 config_.classifier.c_str(), device_in_use_.c_str(), fixed_frame_.c_str(),
                 config_.tracker.window_frames);

  tuning_ = tracker_->liveTuning();
  weights_digest_ = tracker_->classifierWeightsDigest();
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ogr3mot::TrackerTuningConfig>>(
      reconfigure_mutex_, pnh_);
  // The server starts at the .cfg defaults (or values left on the parameter server): the YAML's
  // values go in before the callback, which then sees them first.
  ogr3mot::TrackerTuningConfig start;
  start.node_threshold = tuning_.node_threshold;
  start.edge_threshold = tuning_.edge_threshold;
  start.min_score = tuning_.min_score;
  start.max_time_since_update = tuning_.max_time_since_update;
  reconfigure_->updateConfig(start);
  reconfigure_->setCallback([this](const ogr3mot::TrackerTuningConfig& request, std::uint32_t) {
    onReconfigure(request);
  });

  publisher_ = nh_.advertise<ogr3mot::Track3DArray>("tracks", 10);
  if (!output_frame_.empty())
    local_publisher_ = nh_.advertise<ogr3mot::Track3DArray>("local_tracks", 10);
  reset_service_ = pnh_.advertiseService("reset", &TrackerRos::onReset, this);
  subscriber_.subscribe(nh_, "detections", 10);
  // Registered before the tf filter, so it sees every message before the filter can pass it.
  subscriber_.registerCallback(&TrackerRos::onArrival, this);
  expiry_timer_ = nh_.createWallTimer(::ros::WallDuration(0.05),
                                      [this](const ::ros::WallTimerEvent&) { expireWaiting(); });
  tf_filter_ = std::make_unique<tf2_ros::MessageFilter<ogr3mot::Detection3DArray>>(
      subscriber_, tf_buffer_, fixed_frame_, static_cast<std::uint32_t>(tf_queue_size), nh_);
  tf_filter_->registerCallback(&TrackerRos::onDetections, this);
  tf_filter_->registerFailureCallback(boost::bind(
      &TrackerRos::onTransformFailure, this, boost::placeholders::_1, boost::placeholders::_2));
  worker_ = std::thread(&TrackerRos::workerLoop, this);
  // Last, after the subscription: a client that has seen a report with values (the first comes
  // from the timer; add() publishes only a placeholder without values) and is connected to the
  // detections topic loses no message (another nodelet of the manager may have connected first).
  diagnostics_.setHardwareID("ogr3mot_tracker");
  diagnostics_.add("tracker", this, &TrackerRos::produceDiagnostics);
  diagnostics_timer_ = nh_.createTimer(
      ::ros::Duration(1.0), [this](const ::ros::TimerEvent&) { diagnostics_.force_update(); });
}

TrackerRos::~TrackerRos() {
  stopCallbacks();
  std::size_t unprocessed = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    unprocessed = (pending_ ? 1 : 0) + waiting_.size();
    drops_["shutdown"] += unprocessed;  // the books balance to the last message
  }
  if (unprocessed > 0) {
    ROS_WARN_NAMED(name_, "%s: stopped with %zu message(s) not tracked (counted as 'shutdown')",
                   name_.c_str(), unprocessed);
  }
  // The tracker owns the classifier (libtorch/CUDA objects for nmp): released here, while the
  // nodelet is unloaded, never by a static destructor.
  tracker_.reset();
}

void TrackerRos::stopCallbacks() {
  // Each shutdown/stop waits for a callback in progress, so none runs after this returns.
  subscriber_.unsubscribe();
  tf_filter_.reset();
  expiry_timer_.stop();
  diagnostics_timer_.stop();
  reset_service_.shutdown();
  reconfigure_.reset();  // its service and callback
}

void TrackerRos::countDrop(const std::string& reason) {
  ++drops_[reason];
}

void TrackerRos::onArrival(const ogr3mot::Detection3DArray::ConstPtr& message) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++received_;
  last_arrival_ = ::ros::WallTime::now();
  waiting_[message.get()] = last_arrival_;
  if (!clock_mismatch_warned_) warnOnClockMismatch(message->header.stamp);
}

// mutex_ held.
void TrackerRos::warnOnClockMismatch(const ::ros::Time& stamp) {
  const ::ros::Time now = ::ros::Time::now();
  if (now.isZero()) return;  // simulated time before the first /clock message
  const double behind_s = (now - stamp).toSec();
  if (std::abs(behind_s) <= kClockMismatchS) return;
  clock_mismatch_warned_ = true;
  ROS_WARN_NAMED(name_,
                 "%s: detection stamps are %.0f s %s the ROS clock (%s time). Replaying a bag? "
                 "Set /use_sim_time true before the nodes start and play it with 'rosbag play "
                 "--clock' (docs/ros.md, bags and replay). Otherwise synchronise the detector's "
                 "clock: latencies and tf lookups are wrong until then.",
                 name_.c_str(), std::abs(behind_s), behind_s > 0 ? "behind" : "ahead of",
                 ::ros::Time::isSimTime() ? "simulated" : "wall");
}

void TrackerRos::expireWaiting() {
  const ::ros::WallTime now = ::ros::WallTime::now();
  const std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    if ((now - it->second).toSec() <= tf_timeout_s_) {
      ++it;
      continue;
    }
    countDrop("transform_timeout");
    ROS_WARN_THROTTLE_NAMED(5.0, name_,
                            "%s: detections waited more than %.2f s for a transform "
                            "to '%s'",
                            name_.c_str(), tf_timeout_s_, fixed_frame_.c_str());
    it = waiting_.erase(it);
  }
}

void TrackerRos::onDetections(const ogr3mot::Detection3DArray::ConstPtr& message) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (waiting_.erase(message.get()) == 0) return;  // already dropped on timeout
    if (pending_) countDrop("queue_full");  // the tracker fell behind: the newer message wins
    pending_ = message;
  }
  wake_.notify_one();
}

void TrackerRos::onTransformFailure(const ogr3mot::Detection3DArray::ConstPtr& message,
                                    tf2_ros::FilterFailureReason reason) {
  const char* name = reason == tf2_ros::filter_failure_reasons::EmptyFrameID ? "empty_frame_id"
                     : reason == tf2_ros::filter_failure_reasons::OutTheBack ? "transform_too_old"
                                                                             : "no_transform";
  const std::lock_guard<std::mutex> lock(mutex_);
  if (waiting_.erase(message.get()) == 0) return;  // already dropped on timeout
  countDrop(name);
  ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: dropped detections in frame '%s' at %.3f: %s",
                          name_.c_str(), message->header.frame_id.c_str(),
                          message->header.stamp.toSec(), name);
}

bool TrackerRos::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    reset_requested_ = true;
    ++service_resets_;
  }
  wake_.notify_one();
  response.success = true;
  response.message = "tracks will be dropped before the next detections";
  return true;
}

void TrackerRos::workerLoop() {
  while (true) {
    ogr3mot::Detection3DArray::ConstPtr message;
    bool reset = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || pending_ || reset_requested_; });
      if (stop_) return;
      std::swap(message, pending_);
      std::swap(reset, reset_requested_);
      if (message && pending_tuning_) {
        applyTuning(*pending_tuning_);
        pending_tuning_.reset();
      }
    }
    if (reset) {
      tracker_->reset();
      ROS_WARN_NAMED(name_, "%s: reset by service call, all tracks dropped", name_.c_str());
    }
    if (message) process(message);
  }
}

void TrackerRos::publishInOutputFrame(const ogr3mot::Track3DArray& tracks) {
  Eigen::Isometry3d output_from_fixed;
  try {
    output_from_fixed = tf2::transformToEigen(
        tf_buffer_.lookupTransform(output_frame_, fixed_frame_, tracks.header.stamp));
  } catch (const tf2::TransformException& error) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++local_tracks_failed_;
    ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: no local_tracks in '%s': %s", name_.c_str(),
                            output_frame_.c_str(), error.what());
    return;
  }
  auto local = boost::make_shared<ogr3mot::Track3DArray>();
  local->header.stamp = tracks.header.stamp;
  local->header.frame_id = output_frame_;
  local->tracks.reserve(tracks.tracks.size());
  for (const ogr3mot::Track3D& track : tracks.tracks) {
    local->tracks.push_back(transformTrack(track, output_from_fixed));
  }
  local_publisher_.publish(boost::shared_ptr<const ogr3mot::Track3DArray>(std::move(local)));
}

void TrackerRos::onReconfigure(const ogr3mot::TrackerTuningConfig& request) {
  LiveTuning tuning;
  tuning.node_threshold = static_cast<float>(request.node_threshold);
  tuning.edge_threshold = static_cast<float>(request.edge_threshold);
  tuning.min_score = request.min_score;
  tuning.max_time_since_update = request.max_time_since_update;
  const std::lock_guard<std::mutex> lock(mutex_);
  pending_tuning_ = tuning;
}

// Worker thread, mutex_ held: between two frames.
void TrackerRos::applyTuning(const LiveTuning& tuning) {
  try {
    tracker_->retune(tuning);
  } catch (const std::invalid_argument& error) {  // the .cfg's ranges are the tracker's
    ROS_ERROR_NAMED(name_, "%s: reconfigure refused: %s", name_.c_str(), error.what());
    return;
  }
  tuning_ = tuning;  // a heuristic fallback keeps it: it replaces the classifier, not the tracker
  ROS_INFO_NAMED(name_,
                 "%s: node threshold %.3f, edge threshold %.3f, min score %.3f, max time "
                 "since update %.2f s from the next frame on",
                 name_.c_str(), tuning.node_threshold, tuning.edge_threshold, tuning.min_score,
                 tuning.max_time_since_update);
}

void TrackerRos::process(const ogr3mot::Detection3DArray::ConstPtr& message) {
  Eigen::Isometry3d fixed_from_sensor = Eigen::Isometry3d::Identity();
  if (message->header.frame_id != fixed_frame_) {
    try {
      fixed_from_sensor = tf2::transformToEigen(tf_buffer_.lookupTransform(
          fixed_frame_, message->header.frame_id, message->header.stamp));
    } catch (const tf2::TransformException& error) {
      const std::lock_guard<std::mutex> lock(mutex_);
      countDrop("transform_failed");
      ROS_WARN_THROTTLE_NAMED(5.0, name_, "%s: %s", name_.c_str(), error.what());
      return;
    }
  }
  try {
    track(message, fixed_from_sensor);
    consecutive_errors_ = 0;
  } catch (const std::exception& error) {  // torch, c10 and CUDA errors, bad_alloc, logic_error
    onTrackerError(error.what());
  } catch (...) {
    onTrackerError("an exception of unknown type");
  }
}

void TrackerRos::onTrackerError(const std::string& what) {
  ++consecutive_errors_;
  tracker_->reset();
  const bool fall_back =
      consecutive_errors_ >= kMaxConsecutiveErrors && config_.classifier != "heuristic";
  if (fall_back) {
    PipelineConfig heuristic = config_;
    heuristic.classifier = "heuristic";
    tracker_->replaceClassifier(makePipelineClassifier(heuristic, log_));
    consecutive_errors_ = 0;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  countDrop("tracker_error");
  last_error_ = what;
  ROS_ERROR_THROTTLE_NAMED(1.0, name_,
                           "%s: tracking a frame failed, frame dropped and tracks "
                           "reset: %s",
                           name_.c_str(), what.c_str());
  if (fall_back) {
    classifier_fallback_ = true;
    weights_digest_ = tracker_->classifierWeightsDigest();
    device_in_use_ = tracker_->classifierDevice();
    ROS_ERROR_NAMED(name_,
                    "%s: classifier '%s' failed %d frames in a row: the heuristic "
                    "classifier runs from now on",
                    name_.c_str(), config_.classifier.c_str(), kMaxConsecutiveErrors);
  }
}

void TrackerRos::track(const ogr3mot::Detection3DArray::ConstPtr& message,
                       const Eigen::Isometry3d& fixed_from_sensor) {
  const ::ros::WallTime started = ::ros::WallTime::now();
  Frame frame;
  frame.timestamp = message->header.stamp.toSec();
  frame.ego_pose = fixed_from_sensor;  // the sensor's position stands in for the ego's
  frame.detections.reserve(message->detections.size());
  RejectionCounter labels;
  for (const ogr3mot::Detection3D& input : message->detections) {
    const ConvertedDetection converted = toCoreDetection(input, fixed_from_sensor);
    if (converted.detection) {
      frame.detections.push_back(*converted.detection);
    } else {
      labels.add(*converted.rejection);
    }
  }

  const FrameOutcome outcome = tracker_->step(frame);
  boost::shared_ptr<ogr3mot::Track3DArray> output;
  std::uint64_t withheld = 0;
  if (outcome != FrameOutcome::kRejectedOutOfOrder) {
    output = boost::make_shared<ogr3mot::Track3DArray>();
    output->header.stamp = message->header.stamp;
    output->header.frame_id = fixed_frame_;
    output->tracks.reserve(tracker_->tracks().size());
    for (const Track& track : tracker_->tracks()) {
      if (!track.confirmed && !publish_unconfirmed_) {
        ++withheld;
        continue;
      }
      output->tracks.push_back(toTrackMessage(track));
    }
  }
  if (output) {
    publisher_.publish(boost::shared_ptr<const ogr3mot::Track3DArray>(output));
    if (!output_frame_.empty()) publishInOutputFrame(*output);
  }

  const double latency = (::ros::Time::now() - message->header.stamp).toSec();
  const double processing = (::ros::WallTime::now() - started).toSec();
  const std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t r = 0; r < kNumRejectReasons; ++r) {
    const auto reason = static_cast<RejectReason>(r);
    rejected_labels_.add(reason, labels.count(reason));
  }
  tracker_counters_ = tracker_->counters();
  stage_times_ = tracker_->stageTimes();
  active_tracks_ = tracker_->updater().tracks().size();
  unconfirmed_withheld_ += withheld;
  if (!output) {
    countDrop("out_of_order");
    return;
  }
  ++published_;
  processing_s_sum_ += processing;
  max_processing_s_ = std::max(max_processing_s_, processing);
  last_error_.clear();
  last_latency_s_ = latency;
  max_latency_s_ = std::max(max_latency_s_, latency);
  if (latency > deadline_s_) ++deadline_misses_;
}

void TrackerRos::produceDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const ::ros::WallTime now = ::ros::WallTime::now();
  const double elapsed = (now - last_report_).toSec();
  const double input_rate = elapsed > 0 ? (received_ - received_at_last_report_) / elapsed : 0.0;
  received_at_last_report_ = received_;
  last_report_ = now;

  std::uint64_t dropped = 0;
  for (const auto& [reason, count] : drops_) dropped += count;
  if (classifier_fallback_) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "classifier '" + config_.classifier + "' failed: heuristic classifier running");
  } else if (!last_error_.empty()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "tracking failed: " + last_error_);
  } else if (received_ > 0 && (now - last_arrival_).toSec() > input_timeout_s_) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   "no detections for more than " + std::to_string(input_timeout_s_) + " s");
  } else if (last_latency_s_ > deadline_s_) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "end-to-end latency over the deadline");
  } else if (dropped > 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "input messages dropped");
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "tracking");
  }
  const double frames = std::max<double>(1.0, static_cast<double>(stage_times_.frames));
  status.add("active tracks", active_tracks_);
  status.add("input rate (Hz)", input_rate);
  status.add("messages received", received_);
  status.add("messages published", published_);
  status.add("unconfirmed boxes withheld", unconfirmed_withheld_);
  status.add("messages dropped", dropped);
  for (const auto& [reason, count] : drops_) status.add("dropped: " + reason, count);
  status.add("graph build (ms, mean)", 1000.0 * stage_times_.graph_build / frames);
  status.add("classify (ms, mean)", 1000.0 * stage_times_.classify / frames);
  status.add("update (ms, mean)", 1000.0 * stage_times_.update / frames);
  const double published = std::max<double>(1.0, static_cast<double>(published_));
  status.add("frame processing (ms, mean)", 1000.0 * processing_s_sum_ / published);
  status.add("frame processing (ms, max)", 1000.0 * max_processing_s_);
  status.add("end-to-end latency (s, last)", last_latency_s_);
  status.add("end-to-end latency (s, max)", max_latency_s_);
  status.add("deadline (s)", deadline_s_);
  status.add("deadline misses", deadline_misses_);
  status.add("nodelet", name_);
  status.add("tracker resets (time jumped back)", tracker_counters_.resets);
  status.add("tracker resets (service)", service_resets_);
  status.add("seconds since the last detections",
             received_ > 0 ? (now - last_arrival_).toSec() : 0.0);
  status.add("invalid classifier scores (set to 0)", tracker_counters_.invalid_scores);
  status.add("edges over budget", tracker_counters_.edges_over_budget);
  status.add("births over budget", tracker_counters_.births_over_budget);
  if (!output_frame_.empty())
    status.add("local_tracks not published (no transform)", local_tracks_failed_);
  status.add("node threshold", tuning_.node_threshold);
  status.add("edge threshold", tuning_.edge_threshold);
  status.add("min score", tuning_.min_score);
  status.add("max time since update (s)", tuning_.max_time_since_update);
  status.add("detections without velocity (config uses velocity)",
             tracker_counters_.detections_without_velocity);
  // The whole process's malloc heap (the manager's other nodelets included): a soak test reads
  // its growth (test/ros/soak_check.py).
  const struct mallinfo2 heap = mallinfo2();
  status.add("heap in use (bytes)", heap.uordblks + heap.hblkhd);
  status.add("classifier",
             classifier_fallback_ ? std::string("heuristic (fallback)") : config_.classifier);
  status.add("model path", config_.model_path);
  status.add("model weights (sha256)",
             weights_digest_.empty() ? std::string("none") : weights_digest_);
  status.add("device", config_.device);
  status.add("device in use", device_in_use_);
  if (!last_error_.empty()) status.add("last error", last_error_);
  for (std::size_t r = 0; r < kNumRejectReasons; ++r) {
    const auto reason = static_cast<RejectReason>(r);
    const std::uint64_t count =
        tracker_counters_.detections.count(reason) + rejected_labels_.count(reason);
    status.add("rejected detections: " + std::string(rejectReasonName(reason)), count);
  }
}

}  // namespace ogr3mot::ros
