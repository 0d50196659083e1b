#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "ogr3mot/classifier.h"
#include "ogr3mot/detection_validator.h"
#include "ogr3mot/duplicate_suppressor.h"
#include "ogr3mot/frame_budget.h"
#include "ogr3mot/frame_window.h"
#include "ogr3mot/graph_builder.h"
#include "ogr3mot/id_continuity.h"
#include "ogr3mot/log_sink.h"
#include "ogr3mot/residual_tracks.h"
#include "ogr3mot/track.h"
#include "ogr3mot/track_updater.h"

namespace ogr3mot {

struct TrackerConfig {
  std::size_t window_frames = 3;  // T (Sec. 3.3: T = 3 in all experiments)
  // A frame older than the last by more than this (a bag loop, a replay) resets the tracker; a
  // duplicate or slightly older frame is rejected and counted.
  double reset_on_jump_back = 1.0;
  // Also report tracks that were not matched in the newest frame (Kalman-predicted boxes).
  bool output_coasting_tracks = false;
  // Our option (not in the paper): the tracking_score of what is reported beside the updated
  // tracks (coasting tracks, and preliminary detections with updater.output_preliminary) is
  // multiplied by this. The nuScenes devkit ranks tracks by their mean score, so at 0.01 an
  // unconfirmed preliminary ranks last and a confirmed one lowers only short tracks' means.
  // 1 = scored like updated tracks.
  double held_back_score_scale = 1.0;
  // Our option (not in the paper): also report tentative births (updater.confirm_threshold) at
  // once, with their score and Track::confirmed false, until a second detection confirms them.
  bool report_tentative = false;
  ResidualTracksConfig residual;
  IdContinuityConfig id_continuity;
  DetectionValidatorConfig validator;
  DuplicateSuppressorConfig duplicates;
  FrameBudgetConfig budget;
  GraphBuilderConfig graph;
  TrackUpdaterConfig updater;
};

enum class FrameOutcome {
  kTracked,
  kTrackedAfterReset,   // time jumped back beyond the threshold: tracks were dropped first
  kRejectedOutOfOrder,  // duplicate or slightly older timestamp: nothing changed
};

// Wall time spent per stage, summed over frames (the stages of the paper's runtime table).
struct StageTimes {
  double graph_build = 0.0;
  double classify = 0.0;
  double update = 0.0;
  std::uint64_t frames = 0;
  // Graph sizes summed over frames, to put the times in context.
  std::uint64_t detection_nodes = 0;
  std::uint64_t track_nodes = 0;
  std::uint64_t detection_edges = 0;
  std::uint64_t track_edges = 0;
};

struct TrackerCounters {
  std::uint64_t frames_tracked = 0;
  std::uint64_t frames_rejected_out_of_order = 0;
  std::uint64_t resets = 0;
  std::uint64_t invalid_scores = 0;     // classifier outputs that were not probabilities (set to 0)
  std::uint64_t edges_over_budget = 0;  // edges cut by graph.max_edges_per_node
  std::uint64_t births_over_budget = 0;  // births refused at budget.max_tracks live tracks
  // Detections without velocity while graph.use_velocity is on (a model trained with detector
  // velocities): tracked, with zero velocity features.
  std::uint64_t detections_without_velocity = 0;
  RejectionCounter detections;  // detections dropped by the validator, by reason
};

// The thresholds a vehicle tunes while running (the nodelet's dynamic_reconfigure), applied from
// the next frame on. Their ranges are the config loader's (pipeline_config.cpp) and the .cfg's
// (cfg/TrackerTuning.cfg, compared in a test).
struct LiveTuning {
  float node_threshold = 0.5F;         // updater.node_threshold
  float edge_threshold = 0.5F;         // updater.edge_threshold
  double min_score = 0.0;              // min_score
  double max_time_since_update = 1.5;  // updater.max_time_since_update (s)
};
struct TuningRange {
  double low;
  double high;
};
inline constexpr TuningRange kThresholdRange{0.0, 1.0};             // node, edge, min_score
inline constexpr TuningRange kMaxTimeSinceUpdateRange{1e-3, 60.0};  // s

// One online tracking step per frame (docs/architecture.md): predict, window, graph, classify,
// update.
class Tracker {
 public:
  Tracker(TrackerConfig config, std::unique_ptr<Classifier> classifier, LogSink& log);

  FrameOutcome step(const Frame& frame);
  // The tracks reported after the last tracked frame.
  const std::vector<Track>& tracks() const { return output_; }
  // Drops every track (time jump, service call, error); track ids continue after it.
  void reset();
  // Another classifier from the next frame on (the nodelet's fallback after model errors); the
  // tracks, counters and id counter stay.
  void replaceClassifier(std::unique_ptr<Classifier> classifier);
  // The running classifier's weights digest (Classifier::weightsDigest; "" for parameter-free).
  std::string classifierWeightsDigest() const { return classifier_->weightsDigest(); }
  // Where the running classifier runs (Classifier::computeDevice).
  std::string classifierDevice() const { return classifier_->computeDevice(); }

  LiveTuning liveTuning() const;
  // Throws std::invalid_argument (naming the value) for a value outside its range.
  void retune(const LiveTuning& tuning);

  const TrackerCounters& counters() const { return counters_; }
  const StageTimes& stageTimes() const { return times_; }
  const TrackingGraph& lastGraph() const { return graph_; }
  const GraphScores& lastScores() const { return scores_; }
  const TrackUpdater& updater() const { return updater_; }
  const TrackerConfig& config() const { return config_; }

 private:
  void countDetectionsWithoutVelocity();
  void countRefusedBirths();
  // ResidualTracks' step; with keep_id_at_birth, hands this step's preliminaries their residual
  // ids and ends the chains whose preliminaries were confirmed.
  void reportResiduals(double dt);

  TrackerConfig config_;
  std::unique_ptr<Classifier> classifier_;
  LogSink& log_;
  DetectionValidator validator_;
  DuplicateSuppressor duplicates_;
  FrameBudget budget_;
  FrameWindow window_;
  GraphBuilder builder_;
  TrackUpdater updater_;
  ResidualTracks residual_;
  IdContinuity ids_;
  std::vector<std::uint32_t> reserved_ids_;   // residual ids handed to the last preliminaries
  std::vector<std::size_t> unclaimed_nodes_;  // scratch: the newest detection nodes no track took
  std::vector<std::size_t> unclaimed_;        // scratch: their indices in the newest frame
  std::vector<double> residual_scores_;       // scratch: their residual scores
  TrackingGraph graph_;
  GraphScores scores_;
  Frame validated_;
  std::vector<Track> output_;
  std::int64_t next_sequence_ = 0;
  bool has_last_ = false;
  double last_timestamp_ = 0.0;
  TrackerCounters counters_;
  StageTimes times_;
};

}  // namespace ogr3mot
