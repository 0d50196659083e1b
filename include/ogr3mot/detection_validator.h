#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "ogr3mot/detection.h"

namespace ogr3mot {

// Why a detection was not given to the tracker.
enum class RejectReason : std::uint8_t {
  kNonFinite = 0,            // NaN or inf in position, size, yaw, velocity or score
  kNonPositiveSize = 1,      // width, length or height <= 0
  kScoreOutOfRange = 2,      // score outside [0, 1]
  kBelowMinScore = 3,        // valid, but below the configured minimum score
  kUnknownClass = 4,         // label is not a tracked class (counted where labels are parsed)
  kCrossClassDuplicate = 5,  // the same object also detected as another, higher-scored class
  kOutOfBounds = 6,          // finite but implausible: too far from the ego, too large or too fast
  kOverBudget = 7,  // beyond the per-frame budget of its class, lowest scores first (FrameBudget)
};

inline constexpr std::size_t kNumRejectReasons = 8;

std::string_view rejectReasonName(RejectReason reason);

// Running counts of rejected detections by reason, for diagnostics.
class RejectionCounter {
 public:
  void add(RejectReason reason, std::uint64_t count = 1);
  std::uint64_t count(RejectReason reason) const;
  std::uint64_t total() const;
  void reset() { counts_.fill(0); }

 private:
  std::array<std::uint64_t, kNumRejectReasons> counts_{};
};

// Bounds of plausible input (docs/reliability.md): one detection at 1e6 m would move the graph
// centre (the mean of all detections, Sec. 3.1) and change every other detection's features.
struct DetectionValidatorConfig {
  double min_score = 0.0;
  double max_range = 500.0;    // m, 3D distance of the box centre from the ego
  double max_box_size = 50.0;  // m, each of width, length and height
  double max_speed = 100.0;    // m/s, detector velocity
};

// Decides, per detection, whether it is fit for tracking. Bad input never throws: it is dropped and
// counted, so one broken detection cannot take down a frame.
class DetectionValidator {
 public:
  explicit DetectionValidator(DetectionValidatorConfig config = {}) : config_(config) {}

  // std::nullopt when the detection is usable, otherwise the first reason it is not. `ego` is
  // the ego position in the detection's frame (max_range is measured from it).
  std::optional<RejectReason> check(const Detection& detection,
                                    const Eigen::Vector3d& ego = Eigen::Vector3d::Zero()) const;

  // Removes unusable detections in place, adding each rejection to counter; returns how many
  // were removed. Keeps the order of the remaining detections.
  std::size_t filter(std::vector<Detection>& detections, RejectionCounter& counter,
                     const Eigen::Vector3d& ego = Eigen::Vector3d::Zero()) const;

  const DetectionValidatorConfig& config() const { return config_; }
  void setMinScore(double min_score) { config_.min_score = min_score; }

 private:
  DetectionValidatorConfig config_;
};

}  // namespace ogr3mot
