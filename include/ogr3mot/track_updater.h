#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "ogr3mot/assignment_search.h"
#include "ogr3mot/frame_window.h"
#include "ogr3mot/kalman_bank.h"
#include "ogr3mot/track.h"
#include "ogr3mot/track_record.h"
#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

// How a track picks its detections. kAlgorithm1: the paper's greedy update over detection and
// track edges of the whole window. kNaive: the ablation "naive matching" (Table 3): only the
// track edges of the newest frame, each track taking its most probable one. kDetectionEdges: the
// MPN baseline (Sec. 4.2), a graph without track nodes: a track is the sequence of its matched
// detections and takes the newest-frame detection with the most active detection edges to them.
enum class Matching { kAlgorithm1, kNaive, kDetectionEdges };

// The output tracking_score (what AMOTA ranks tracks by), from the track's matched detections:
// the mean detector score (kDetection), the mean node probability of the classifier
// (kClassifier), or the geometric mean of the two (kGeometric).
enum class TrackScore { kDetection, kClassifier, kGeometric };
double combineTrackScore(TrackScore kind, double detection_mean, double classifier_mean);

struct TrackUpdaterConfig {
  Matching matching = Matching::kAlgorithm1;
  // Sec. 3.2: elements with probability >= 0.5 are active.
  float node_threshold = 0.5F;
  float edge_threshold = 0.5F;
  // Termination (Sec. 3.2): a track is ended once it has not been updated for this long
  // (1.5 s = the paper's three steps at 2 Hz).
  double max_time_since_update = 1.5;
  // Keeps the exhaustive assignment search small: the candidates of a track per frame are the
  // detections behind its most probable active track edges.
  std::size_t max_candidates_per_frame = 6;
  std::uint32_t seed = 0;  // for Algorithm 1's random tie-break
  TrackScore track_score = TrackScore::kDetection;
  // Our option (not in the paper): a free active newest detection whose probability is above
  // this starts a track at once instead of a preliminary one; 1 = never (the two-step rule).
  float birth_threshold = 1.0F;
  // birth_threshold for one class where set (classes.<name>.birth_threshold): e.g. pedestrians,
  // whom the two-step wait loses most often, born at once while cars keep the two steps.
  std::array<std::optional<float>, kNumObjectClasses> class_birth_threshold{};
  // node_threshold for one class where set (classes.<name>.node_threshold): under Algorithm 1
  // it gates births only, so a class whose true detections score low (pedestrians, bicycles)
  // can start tracks that the common threshold would never allow.
  std::array<std::optional<float>, kNumObjectClasses> class_node_threshold{};
  // Our option (not in the paper): a single-detection birth whose probability is below this is
  // tentative (tracked and matched as any track, reported only once a second detection joins
  // it), so a low birth threshold starts tracks early without reporting unconfirmed ones.
  // 0 = every birth reported at once.
  float confirm_threshold = 0.0F;
  // The per-frame budget's bound on live tracks (budget.max_tracks; docs/reliability.md): a birth
  // beyond it is refused and counted, so a clutter storm cannot grow the graph without bound
  // while every track already held keeps running.
  std::size_t max_tracks = 500;
  // Our option (not in the paper): also report each preliminary detection (the first frame of a
  // would-be track) under the id its track takes if the next step confirms it; an unconfirmed
  // one's id is never used again.
  bool output_preliminary = false;
  KalmanConfig kalman;
};

// What the updater decided for one track in the last step.
struct TrackAssignment {
  std::uint32_t track_id = 0;
  std::vector<std::int64_t> nodes;  // detection nodes of the graph, any frame slot
  int quality = 0;                  // Gamma: active detection edges inside the assignment
  bool updated = false;             // the assignment held a newest-frame detection
};

// Owns the tracks and their Kalman bank, and turns classified graphs into track updates:
// Algorithm 1 (greedy assignment by descending track age), the two-step initialisation, and
// termination (all Sec. 3.2 / Suppl. A.2).
class TrackUpdater {
 public:
  explicit TrackUpdater(TrackUpdaterConfig config);

  // Kalman prediction of every track to the newest frame, dt seconds after the last one.
  void predict(double dt);

  // One step on the graph of `window` built from tracks(). `now` is the newest frame's time.
  void apply(const TrackingGraph& graph, const GraphScores& scores, const FrameWindow& window);

  void reset();
  // New activity thresholds and termination time from the next step on (ranges: the caller's).
  void setThresholds(float node_threshold, float edge_threshold, double max_time_since_update);
  const TrackUpdaterConfig& config() const { return config_; }

  const std::vector<TrackRecord>& tracks() const { return records_; }
  const KalmanBank& bank() const { return bank_; }
  // Newest-frame detections waiting for confirmation in the next step.
  const std::vector<DetectionRef>& preliminary() const { return preliminary_; }
  const std::vector<TrackAssignment>& lastAssignments() const { return assignments_; }
  // The newest frame's detection nodes of `graph` that no track took in the last step on it and
  // that are not reported as preliminaries (output_preliminary): what ResidualTracks reports.
  // Computed on demand, so a tracker without residual tracks pays nothing.
  void unclaimedNewest(const TrackingGraph& graph, std::vector<std::size_t>& nodes) const;
  // An id from the tracks' id space that no track will get (for what is reported beside them).
  std::uint32_t newId() { return next_id_++; }
  // Preliminary `p` (of preliminary()) was reported under `id` (a residual track): if the next
  // step confirms it, its track takes that id.
  void reservePreliminaryId(std::size_t p, std::uint32_t id);
  std::size_t lastTerminated() const { return last_terminated_; }
  std::size_t lastInitialised() const { return last_initialised_; }
  std::size_t lastRefusedBirths() const { return last_refused_births_; }  // over max_tracks

  // Snapshot of a track for output. tracking_score = the mean of config's track_score over its
  // matched detections, scaled down linearly with the time since its last update (1 when updated
  // in the newest frame).
  Track snapshot(std::size_t index, double now) const;
  // With output_preliminary, one track per preliminary detection of the newest frame (its box,
  // the detector's velocity if any, config's track_score of its one detection); else none.
  void appendPreliminary(const FrameWindow& window, std::vector<Track>& out) const;

 private:
  // An active track edge as (track, probability, detection node).
  struct ActiveTrackEdge {
    std::int64_t track;
    float probability;
    std::int64_t node;
  };

  void assignDetections(const TrackingGraph& graph, const GraphScores& scores,
                        const FrameWindow& window);
  void assignByDetectionEdges(const TrackingGraph& graph, const GraphScores& scores,
                              const FrameWindow& window, const std::vector<std::size_t>& order);
  void updateTrack(std::size_t track, const Detection& detection, float classifier_score,
                   const DetectionRef& ref, double now);
  void initialiseTracks(const TrackingGraph& graph, const GraphScores& scores,
                        const FrameWindow& window);
  void terminateTracks(double now);
  void recordPosteriors(const FrameWindow& window);
  // A new track from its newest detection and, after the two-step initialisation, the earlier
  // one (nullptr: a single-detection birth).
  // `id` 0 takes the next free id.
  void addTrack(const FrameWindow& window, const DetectionRef& newest, const DetectionRef* earlier,
                float classifier_score_sum, double earlier_time, double now, std::uint32_t id = 0);
  // Whether detection node n is active: its probability reaches its class's node threshold.
  bool activeDetection(const TrackingGraph& graph, const GraphScores& scores,
                       const FrameWindow& window, std::size_t n) const;

  TrackUpdaterConfig config_;
  KalmanBank bank_;
  std::vector<TrackRecord> records_;  // records_[i] belongs to bank_ slot i
  std::vector<DetectionRef> preliminary_;
  // With output_preliminary, beside each preliminary: its reserved id and node probability.
  std::vector<std::uint32_t> preliminary_ids_;
  std::vector<float> preliminary_probability_;
  std::uint32_t next_id_ = 1;
  std::mt19937 rng_;

  // Per-step scratch, reused.
  ActiveEdgeSet active_edges_;
  AssignmentSearch search_;
  std::vector<bool> used_;
  std::vector<std::uint32_t> reserved_id_;
  std::vector<TrackAssignment> assignments_;
  std::vector<AssignmentCandidate> candidates_;
  std::vector<ActiveTrackEdge> track_edges_;  // most probable first within a track
  std::vector<std::size_t> track_order_;      // Algorithm 1's order of the tracks
  std::vector<std::size_t> candidates_per_slot_;
  std::vector<std::pair<std::int64_t, std::int64_t>>
      newest_partners_;                                  // MPN: (source, newest target)
  std::vector<std::pair<std::int64_t, int>> mpn_votes_;  // MPN: (newest node, edges)
  std::size_t last_terminated_ = 0;
  std::size_t last_initialised_ = 0;
  std::size_t last_refused_births_ = 0;
};

}  // namespace ogr3mot
