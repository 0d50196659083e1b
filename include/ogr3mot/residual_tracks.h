#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "ogr3mot/detection.h"
#include "ogr3mot/graph_builder.h"
#include "ogr3mot/object_class.h"
#include "ogr3mot/track.h"
#include "ogr3mot/track_updater.h"

namespace ogr3mot {

// Our option (not in the paper): the detections that no track took, reported as tracks of their
// own below every real track. AMOTA scores a recall level the results never reach as 0, and
// only boxes that keep their id count toward the reachable recall; so the detections the model
// kept out of tracks (late starts, objects never tracked) are linked frame to frame and
// reported at a small fraction of their score (docs/benchmarks.md, thirteenth round). They
// never enter the graph: the tracks themselves do not change.
struct ResidualTracksConfig {
  bool report = false;
  // tracking_score = the mean of `score` over the linked boxes x score_scale.
  double score_scale = 0.01;
  // A track born from a preliminary detection that was reported as a residual takes that
  // residual's id (its earlier frames then count as its own), and the residual chain ends.
  bool keep_id_at_birth = false;
  // As the updater's track_score: the detector's score, the classifier's node probability or
  // their geometric mean.
  TrackScore score = TrackScore::kDetection;
};

class ResidualTracks {
 public:
  // Links within the graph's detection-edge gate of each class (max_speed * dt + margin).
  ResidualTracks(ResidualTracksConfig config,
                 const std::array<ClassGate, kNumObjectClasses>& gates);

  // One frame, `dt` seconds after the last: `unclaimed` indexes the frame's detections that no
  // track took, `scores` gives each its score (config's `score`, before the scale). Each gets
  // the id of the nearest residual of its class in the last frame within the gate (nearest
  // pairs first, each once), else a new id from `new_id`; one Track per detection is appended
  // to `out`.
  void step(const std::vector<Detection>& detections, const std::vector<std::size_t>& unclaimed,
            const std::vector<double>& scores, double dt,
            const std::function<std::uint32_t()>& new_id, std::vector<Track>& out);
  void reset() { last_.clear(); }
  // The id the last step gave to detection `index` of its frame, if it was a residual.
  std::optional<std::uint32_t> idOf(std::size_t index) const;
  // Ends the chains of these ids (their objects are tracks now): the next step links nothing to
  // them.
  void retire(const std::vector<std::uint32_t>& ids);
  const ResidualTracksConfig& config() const { return config_; }

 private:
  struct Residual {
    std::uint32_t id = 0;
    ObjectClass object_class = ObjectClass::kCar;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double score_sum = 0.0;
    std::uint32_t hits = 0;
    double age = 0.0;
    std::size_t detection = 0;  // its detection's index in the frame of the last step
  };
  struct Link {
    double distance;
    std::size_t current;  // position in `unclaimed`
    std::size_t last;     // position in last_
  };

  ResidualTracksConfig config_;
  std::array<ClassGate, kNumObjectClasses> gates_;
  std::vector<Residual> last_;
  std::vector<Residual> current_;
  std::vector<Link> links_;
  std::vector<bool> last_taken_;  // scratch of step(): last_ entries already linked
};

}  // namespace ogr3mot
