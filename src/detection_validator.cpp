#include "ogr3mot/detection_validator.h"

#include <algorithm>
#include <cmath>

namespace ogr3mot {

std::string_view rejectReasonName(RejectReason reason) {
  switch (reason) {
    case RejectReason::kNonFinite:
      return "non_finite";
    case RejectReason::kNonPositiveSize:
      return "non_positive_size";
    case RejectReason::kScoreOutOfRange:
      return "score_out_of_range";
    case RejectReason::kBelowMinScore:
      return "below_min_score";
    case RejectReason::kUnknownClass:
      return "unknown_class";
    case RejectReason::kCrossClassDuplicate:
      return "cross_class_duplicate";
    case RejectReason::kOutOfBounds:
      return "out_of_bounds";
    case RejectReason::kOverBudget:
      return "over_budget";
  }
  return "unknown_reason";
}

void RejectionCounter::add(RejectReason reason, std::uint64_t count) {
  counts_.at(static_cast<std::size_t>(reason)) += count;
}

std::uint64_t RejectionCounter::count(RejectReason reason) const {
  return counts_.at(static_cast<std::size_t>(reason));
}

std::uint64_t RejectionCounter::total() const {
  std::uint64_t sum = 0;
  for (const std::uint64_t c : counts_) sum += c;
  return sum;
}

std::optional<RejectReason> DetectionValidator::check(const Detection& detection,
                                                      const Eigen::Vector3d& ego) const {
  const Box3D& box = detection.box;
  const bool finite = box.center.allFinite() && std::isfinite(box.width) &&
                      std::isfinite(box.length) && std::isfinite(box.height) &&
                      std::isfinite(box.yaw) && std::isfinite(detection.score) &&
                      (!detection.has_velocity || detection.velocity.allFinite());
  if (!finite) return RejectReason::kNonFinite;
  if (box.width <= 0.0 || box.length <= 0.0 || box.height <= 0.0) {
    return RejectReason::kNonPositiveSize;
  }
  if (detection.score < 0.0 || detection.score > 1.0) return RejectReason::kScoreOutOfRange;
  // Written as !(x <= bound), so a non-finite ego position rejects too.
  const bool in_bounds =
      (box.center - ego).norm() <= config_.max_range &&
      std::max({box.width, box.length, box.height}) <= config_.max_box_size &&
      (!detection.has_velocity || detection.velocity.norm() <= config_.max_speed);
  if (!in_bounds) return RejectReason::kOutOfBounds;
  if (detection.score < config_.min_score) return RejectReason::kBelowMinScore;
  return std::nullopt;
}

std::size_t DetectionValidator::filter(std::vector<Detection>& detections,
                                       RejectionCounter& counter,
                                       const Eigen::Vector3d& ego) const {
  const auto first_removed =
      std::remove_if(detections.begin(), detections.end(), [&](const Detection& detection) {
        const std::optional<RejectReason> reason = check(detection, ego);
        if (reason) counter.add(*reason);
        return reason.has_value();
      });
  const auto removed = static_cast<std::size_t>(std::distance(first_removed, detections.end()));
  detections.erase(first_removed, detections.end());
  return removed;
}

}  // namespace ogr3mot
