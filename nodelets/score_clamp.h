#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "adapter_counts.h"

namespace ogr3mot::ros {

// A detector score clamped to [0, 1]; a clamped one is counted as "changed: <field> clamped to
// [0, 1]". NaN stays NaN: the tracker rejects and counts it.
inline float clampedScore(float score, const char* field, AdapterCounts& counts) {
  const float clamped = std::clamp(score, 0.0F, 1.0F);
  if (clamped != score && !std::isnan(score)) {
    counts.count(std::string("changed: ") + field + " clamped to [0, 1]");
  }
  return clamped;
}

}  // namespace ogr3mot::ros
