#include "ogr3mot/frame_budget.h"

#include <algorithm>
#include <array>

namespace ogr3mot {

std::size_t FrameBudget::apply(std::vector<Detection>& detections, RejectionCounter& counter) {
  std::array<std::size_t, kNumObjectClasses> per_class{};
  for (const Detection& d : detections) ++per_class[classIndex(d.object_class)];
  if (detections.size() <= config_.max_detections_per_frame &&
      *std::max_element(per_class.begin(), per_class.end()) <= config_.max_detections_per_class) {
    return 0;  // the common case: nothing to rank
  }
  order_.resize(detections.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return detections[a].score > detections[b].score;
  });
  keep_.assign(detections.size(), false);
  per_class.fill(0);
  std::size_t kept = 0;
  for (const std::size_t i : order_) {
    if (kept == config_.max_detections_per_frame) break;
    keep_[i] =
        ++per_class[classIndex(detections[i].object_class)] <= config_.max_detections_per_class;
    kept += keep_[i] ? 1 : 0;
  }
  std::size_t out = 0;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (keep_[i]) detections[out++] = detections[i];
  }
  const std::size_t dropped = detections.size() - out;
  detections.resize(out);
  counter.add(RejectReason::kOverBudget, dropped);
  return dropped;
}

}  // namespace ogr3mot
