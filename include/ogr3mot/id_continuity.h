#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "ogr3mot/graph_builder.h"
#include "ogr3mot/object_class.h"
#include "ogr3mot/track.h"

namespace ogr3mot {

// Our option (not in the paper): the reported id of an object stays the same when what reports
// it changes (a residual chain that misses a frame, a new track born on an object whose track is
// coasting or lost). The nuScenes devkit counts every change of id on a ground-truth object as
// an ID switch whose box does not count toward the reachable recall (docs/benchmarks.md,
// fifteenth round). Only the reported ids change: the tracks themselves do not.
struct IdContinuityConfig {
  bool enabled = false;
  // s; an id not reported for at most this long can pass to a new one nearby.
  double max_gap = 0.35;
  // The gate is centred on where the vanished id's box would be at its last velocity (from its
  // last two boxes, when they were reported in consecutive frames), not on its last box.
  bool predict_motion = false;
};

// Owns the map from the tracker's internal ids (tracks, preliminaries, residual chains: one id
// space) to the ids it reports. A new internal id takes a vanished reported id of its class
// whose last box lies within max_speed * gap + detection_margin (nearest pairs first, each
// once), else its own; when an earlier holder of a passed-on id is reported again, it takes the
// id back and the later one reverts to its own.
class IdContinuity {
 public:
  IdContinuity(IdContinuityConfig config, const std::array<ClassGate, kNumObjectClasses>& gates);

  // Rewrites the ids of one frame's reported `tracks` (at `timestamp`) in place. An internal id
  // not reported for longer than `forget_after` seconds (the tracker's longest coast) is
  // forgotten.
  void apply(double timestamp, double forget_after, std::vector<Track>& tracks);
  void reset();

 private:
  struct LastBox {
    ObjectClass object_class = ObjectClass::kCar;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // zero unless known
    double time = 0.0;
  };
  struct Handover {
    double distance;
    std::size_t track;       // position in the frame's tracks
    std::uint32_t reported;  // the vanished reported id
  };

  // Who keeps a reported id that several present internal ids map to: the oldest (ids grow).
  void settleClaims(const std::vector<Track>& tracks);
  void handOver(double timestamp, const std::vector<Track>& tracks);
  void revert(std::uint32_t internal);
  void forget(double timestamp, double forget_after);
  void remember(double timestamp, const Track& track);

  IdContinuityConfig config_;
  std::array<ClassGate, kNumObjectClasses> gates_;
  std::unordered_map<std::uint32_t, std::uint32_t> reported_of_;  // internal id -> reported id
  std::unordered_map<std::uint32_t, std::uint32_t> holder_of_;    // reported id -> internal id
  std::unordered_map<std::uint32_t, LastBox> last_box_;           // reported id -> its last box
  std::unordered_map<std::uint32_t, double> last_seen_;        // internal id -> last time reported
  std::unordered_map<std::uint32_t, std::uint32_t> claimant_;  // scratch: reported id -> oldest
  std::vector<Handover> handovers_;                            // scratch of handOver()
  std::vector<std::size_t> fresh_;                             // scratch: new internal ids
  std::optional<double> last_frame_time_;                      // the frame before this one
};

}  // namespace ogr3mot
