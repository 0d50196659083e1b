#pragma once

#include <cstddef>
#include <vector>

#include "ogr3mot/detection.h"
#include "ogr3mot/detection_validator.h"

namespace ogr3mot {

struct DuplicateSuppressorConfig {
  bool enabled = false;       // off by default: the paper leaves this to the detector
  double max_distance = 1.0;  // m, bird's-eye centre distance of a cross-class duplicate
};

// The paper's failure case (iii): one object detected twice as two classes (a truck also seen
// as a bus). In descending score order, like NMS, each surviving detection drops the detections
// of other classes whose centres are closer than max_distance; drops are counted. Neighbours come
// from a sort by x, so this stays O(N log N) for spread-out detections.
class DuplicateSuppressor {
 public:
  explicit DuplicateSuppressor(DuplicateSuppressorConfig config) : config_(config) {}

  // Removes duplicates in place (keeping the order of the rest); returns how many were removed.
  std::size_t suppress(std::vector<Detection>& detections, RejectionCounter& counter);

 private:
  DuplicateSuppressorConfig config_;
  std::vector<std::size_t> order_;     // by x
  std::vector<std::size_t> by_score_;  // by descending score
  std::vector<bool> dropped_;
};

}  // namespace ogr3mot
