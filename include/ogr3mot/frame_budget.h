#pragma once

#include <cstddef>
#include <vector>

#include "ogr3mot/detection.h"
#include "ogr3mot/detection_validator.h"

namespace ogr3mot {

// The per-frame work budget (docs/reliability.md): a frame never brings more than this many
// detections of one class, nor of all classes, into the graph. Its defaults cut nothing on
// KITTI, the synthetic sets or nuScenes-scale input (at most 250 per frame); a dense burst (a
// clutter storm, a broken detector) keeps its best-scored detections instead of taking the
// tracker down. The class cap is below the frame cap so that a storm of one class leaves room
// for the others.
struct FrameBudgetConfig {
  std::size_t max_detections_per_class = 250;
  std::size_t max_detections_per_frame = 500;
};

// Drops the lowest-scored detections beyond either cap (counted: over_budget). The kept
// detections stay in their input order.
class FrameBudget {
 public:
  explicit FrameBudget(FrameBudgetConfig config = {}) : config_(config) {}
  std::size_t apply(std::vector<Detection>& detections, RejectionCounter& counter);

 private:
  FrameBudgetConfig config_;
  std::vector<std::size_t> order_;
  std::vector<bool> keep_;
};

}  // namespace ogr3mot
