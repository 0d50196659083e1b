#include "ogr3mot/track_record.h"

namespace ogr3mot {

std::int64_t TrackRecord::gtIdentity() const {
  std::int64_t best = -1;
  std::uint32_t best_count = 0;
  for (const auto& [gt_id, count] : gt_votes) {
    if (count > best_count) {
      best = gt_id;
      best_count = count;
    }
  }
  return best;
}

void TrackRecord::addGtVote(std::int64_t gt_id) {
  if (gt_id < 0) return;
  for (auto& [id, count] : gt_votes) {
    if (id == gt_id) {
      ++count;
      return;
    }
  }
  gt_votes.emplace_back(gt_id, 1);
}

}  // namespace ogr3mot
