#include "ogr3mot/duplicate_suppressor.h"

#include <algorithm>
#include <numeric>

namespace ogr3mot {

std::size_t DuplicateSuppressor::suppress(std::vector<Detection>& detections,
                                          RejectionCounter& counter) {
  if (!config_.enabled || detections.size() < 2) return 0;
  const auto x_of = [&](std::size_t i) { return detections[i].box.center.x(); };
  order_.resize(detections.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return x_of(a) < x_of(b); });
  by_score_.resize(detections.size());
  std::iota(by_score_.begin(), by_score_.end(), 0);
  std::stable_sort(by_score_.begin(), by_score_.end(), [&](std::size_t a, std::size_t b) {
    return detections[a].score > detections[b].score;
  });
  dropped_.assign(detections.size(), false);
  const double limit = config_.max_distance;
  // Like NMS: the best-scored detection that survives suppresses its cross-class twins.
  for (const std::size_t keep : by_score_) {
    if (dropped_[keep]) continue;
    const Detection& kept = detections[keep];
    auto first = std::lower_bound(order_.begin(), order_.end(), x_of(keep) - limit,
                                  [&](std::size_t i, double x) { return x_of(i) < x; });
    for (auto it = first; it != order_.end() && x_of(*it) <= x_of(keep) + limit; ++it) {
      const Detection& other = detections[*it];
      if (*it == keep || dropped_[*it] || other.object_class == kept.object_class) continue;
      if ((other.box.center - kept.box.center).head<2>().norm() > limit) continue;
      if (other.score > kept.score) continue;  // cannot happen in score order; keeps ties stable
      dropped_[*it] = true;
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (!dropped_[i]) detections[kept++] = detections[i];
  }
  const std::size_t removed = detections.size() - kept;
  detections.resize(kept);
  counter.add(RejectReason::kCrossClassDuplicate, removed);
  return removed;
}

}  // namespace ogr3mot
