#include "ogr3mot/tracker.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ogr3mot {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
constexpr double kUpdatedEpsilon = 1e-6;
}  // namespace

namespace {
// The MPN baseline's graph has no track nodes: its matching needs none, and none are built.
TrackerConfig consistent(TrackerConfig config) {
  if (config.updater.matching == Matching::kDetectionEdges) config.graph.use_track_nodes = false;
  return config;
}
}  // namespace

Tracker::Tracker(TrackerConfig config, std::unique_ptr<Classifier> classifier, LogSink& log)
    : config_(consistent(std::move(config))),
      classifier_(std::move(classifier)),
      log_(log),
      validator_(config_.validator),
      duplicates_(config_.duplicates),
      budget_(config_.budget),
      window_(config_.window_frames),
      builder_(config_.graph),
      updater_(config_.updater),
      residual_(config_.residual, config_.graph.gates),
      ids_(config_.id_continuity, config_.graph.gates) {
  if (!classifier_) throw std::invalid_argument("Tracker needs a classifier");
}

void Tracker::reset() {
  window_.clear();
  updater_.reset();
  residual_.reset();
  ids_.reset();
  reserved_ids_.clear();
  output_.clear();
  has_last_ = false;
}

LiveTuning Tracker::liveTuning() const {
  const TrackUpdaterConfig& updater = updater_.config();
  return {updater.node_threshold, updater.edge_threshold, validator_.config().min_score,
          updater.max_time_since_update};
}

void Tracker::retune(const LiveTuning& tuning) {
  const auto check = [](const char* name, double value, TuningRange range) {
    if (!(value >= range.low && value <= range.high)) {
      std::ostringstream message;
      message << name << " = " << value << " is outside [" << range.low << ", " << range.high
              << "]";
      throw std::invalid_argument(message.str());
    }
  };
  check("node_threshold", tuning.node_threshold, kThresholdRange);
  check("edge_threshold", tuning.edge_threshold, kThresholdRange);
  check("min_score", tuning.min_score, kThresholdRange);
  check("max_time_since_update", tuning.max_time_since_update, kMaxTimeSinceUpdateRange);
  updater_.setThresholds(tuning.node_threshold, tuning.edge_threshold,
                         tuning.max_time_since_update);
  validator_.setMinScore(tuning.min_score);
  config_.updater = updater_.config();
  config_.validator = validator_.config();
}

void Tracker::replaceClassifier(std::unique_ptr<Classifier> classifier) {
  classifier_ = std::move(classifier);
}

void Tracker::countDetectionsWithoutVelocity() {
  const auto missing = static_cast<std::uint64_t>(
      std::count_if(validated_.detections.begin(), validated_.detections.end(),
                    [](const Detection& d) { return !d.has_velocity; }));
  if (missing > 0 && counters_.detections_without_velocity == 0) {
    log_.log(LogLevel::kWarn,
             "detections without velocity while the config uses detector velocities "
             "(graph.use_velocity: true, e.g. a model trained with them): they are tracked with "
             "zero velocity features; for this detector use a config without velocity (counted as "
             "detections without velocity)");
  }
  counters_.detections_without_velocity += missing;
}

void Tracker::countRefusedBirths() {
  const std::size_t refused = updater_.lastRefusedBirths();
  if (refused > 0 && counters_.births_over_budget == 0) {
    log_.log(LogLevel::kWarn, "the tracker holds budget.max_tracks (" +
                                  std::to_string(config_.updater.max_tracks) +
                                  ") live tracks: new births are refused until tracks end (counted "
                                  "as births over budget); every track already held goes on");
  }
  counters_.births_over_budget += refused;
}

void Tracker::reportResiduals(double dt) {
  const bool keep_ids = config_.residual.keep_id_at_birth && !config_.updater.output_preliminary;
  if (keep_ids) {
    // Last step's preliminaries that this step confirmed hold their residual ids now: those
    // chains end here.
    std::vector<std::uint32_t> born;
    for (const std::uint32_t id : reserved_ids_) {
      const auto& records = updater_.tracks();
      if (std::any_of(records.begin(), records.end(),
                      [id](const TrackRecord& record) { return record.id == id; })) {
        born.push_back(id);
      }
    }
    residual_.retire(born);
  }
  updater_.unclaimedNewest(graph_, unclaimed_nodes_);
  unclaimed_.clear();
  residual_scores_.clear();
  for (const std::size_t node : unclaimed_nodes_) {
    const auto index = static_cast<std::size_t>(graph_.detection_refs[node].index);
    unclaimed_.push_back(index);
    residual_scores_.push_back(combineTrackScore(
        config_.residual.score, validated_.detections[index].score, scores_.detection[node]));
  }
  residual_.step(
      validated_.detections, unclaimed_, residual_scores_, dt, [this] { return updater_.newId(); },
      output_);
  reserved_ids_.clear();
  if (!keep_ids) return;
  const std::vector<DetectionRef>& preliminary = updater_.preliminary();
  for (std::size_t p = 0; p < preliminary.size(); ++p) {
    const std::optional<std::uint32_t> id =
        residual_.idOf(static_cast<std::size_t>(preliminary[p].index));
    if (!id) continue;
    updater_.reservePreliminaryId(p, *id);
    reserved_ids_.push_back(*id);
  }
}

FrameOutcome Tracker::step(const Frame& frame) {
  FrameOutcome outcome = FrameOutcome::kTracked;
  if (has_last_ && frame.timestamp <= last_timestamp_) {
    const double back = last_timestamp_ - frame.timestamp;
    if (back <= config_.reset_on_jump_back) {
      ++counters_.frames_rejected_out_of_order;
      std::ostringstream message;
      message << "rejected a frame at t=" << frame.timestamp << " s: not newer than the last ("
              << last_timestamp_ << " s)";
      log_.log(LogLevel::kWarn, message.str());
      return FrameOutcome::kRejectedOutOfOrder;
    }
    std::ostringstream message;
    message << "time jumped back by " << back << " s (more than " << config_.reset_on_jump_back
            << " s): resetting the tracker, " << updater_.tracks().size() << " tracks dropped";
    log_.log(LogLevel::kWarn, message.str());
    reset();
    ++counters_.resets;
    outcome = FrameOutcome::kTrackedAfterReset;
  }

  validated_.timestamp = frame.timestamp;
  validated_.ego_pose = frame.ego_pose;
  validated_.detections.assign(frame.detections.begin(), frame.detections.end());
  validator_.filter(validated_.detections, counters_.detections, frame.ego_pose.translation());
  duplicates_.suppress(validated_.detections, counters_.detections);
  budget_.apply(validated_.detections, counters_.detections);
  if (config_.graph.use_velocity) countDetectionsWithoutVelocity();

  const Clock::time_point build_start = Clock::now();
  const double dt = has_last_ ? frame.timestamp - last_timestamp_ : 0.0;
  if (has_last_) updater_.predict(dt);
  window_.push(next_sequence_++, validated_);
  builder_.build(window_, updater_.tracks(), graph_);
  counters_.edges_over_budget = builder_.droppedEdges();
  times_.graph_build += secondsSince(build_start);
  times_.detection_nodes += graph_.numDetections();
  times_.track_nodes += graph_.numTrackNodes();
  times_.detection_edges += graph_.numDetectionEdges();
  times_.track_edges += graph_.numTrackEdges();

  const Clock::time_point classify_start = Clock::now();
  classifier_->classify(graph_, scores_);
  const std::size_t invalid = scores_.replaceInvalid();
  if (invalid > 0 && counters_.invalid_scores == 0) {
    log_.log(LogLevel::kError,
             "the classifier gave scores that are not probabilities (NaN, inf or "
             "outside [0, 1]): they count as inactive (counted as invalid scores)");
  }
  counters_.invalid_scores += invalid;
  times_.classify += secondsSince(classify_start);

  const Clock::time_point update_start = Clock::now();
  updater_.apply(graph_, scores_, window_);
  countRefusedBirths();
  output_.clear();
  for (std::size_t i = 0; i < updater_.tracks().size(); ++i) {
    const TrackRecord& record = updater_.tracks()[i];
    if (record.tentative && !config_.report_tentative) continue;
    const bool updated = frame.timestamp - record.last_update_time < kUpdatedEpsilon;
    if (!updated && !config_.output_coasting_tracks) continue;
    output_.push_back(updater_.snapshot(i, frame.timestamp));
    output_.back().confirmed = !record.tentative;
    if (!updated) output_.back().tracking_score *= config_.held_back_score_scale;
  }
  const std::size_t first_preliminary = output_.size();
  updater_.appendPreliminary(window_, output_);
  for (std::size_t i = first_preliminary; i < output_.size(); ++i) {
    output_[i].tracking_score *= config_.held_back_score_scale;
  }
  if (config_.residual.report) reportResiduals(dt);
  if (config_.id_continuity.enabled) {
    // An internal id can come back after its longest coast (then it is terminated).
    ids_.apply(frame.timestamp,
               updater_.config().max_time_since_update + config_.id_continuity.max_gap, output_);
  }
  times_.update += secondsSince(update_start);
  ++times_.frames;

  has_last_ = true;
  last_timestamp_ = frame.timestamp;
  ++counters_.frames_tracked;
  return outcome;
}

}  // namespace ogr3mot
