#include "ogr3mot/assignment_search.h"

#include <algorithm>
#include <map>

namespace ogr3mot {

std::int64_t ActiveEdgeSet::key(std::int64_t a, std::int64_t b) const {
  const auto n = static_cast<std::int64_t>(num_nodes_);
  return std::min(a, b) * n + std::max(a, b);
}

void ActiveEdgeSet::assign(std::size_t num_nodes, const std::vector<std::int64_t>& source,
                           const std::vector<std::int64_t>& target,
                           const std::vector<float>& probability, float threshold) {
  num_nodes_ = num_nodes;
  keys_.clear();
  for (std::size_t e = 0; e < source.size(); ++e) {
    if (probability[e] < threshold) continue;
    keys_.push_back(key(source[e], target[e]));
  }
  std::sort(keys_.begin(), keys_.end());
}

bool ActiveEdgeSet::contains(std::int64_t a, std::int64_t b) const {
  return std::binary_search(keys_.begin(), keys_.end(), key(a, b));
}

namespace {

// Exhaustive search over one choice (or none) per frame slot; T is small (3) and candidates per
// slot are capped by the caller, so this stays tiny.
class AssignmentEnumerator {
 public:
  AssignmentEnumerator(const std::vector<std::vector<const AssignmentCandidate*>>& slots,
                       const ActiveEdgeSet& edges)
      : slots_(slots), edges_(edges) {}

  void run() { visit(0, 0, 0.0); }
  std::vector<std::vector<std::int64_t>> best;
  int best_quality = -1;

 private:
  void visit(std::size_t slot, int quality, double score_sum) {
    if (slot == slots_.size()) {
      if (chosen_.empty()) return;
      consider(quality, score_sum);
      return;
    }
    visit(slot + 1, quality, score_sum);  // nothing from this slot
    for (const AssignmentCandidate* candidate : slots_[slot]) {
      int gained = 0;
      for (const std::int64_t other : chosen_) gained += edges_.contains(other, candidate->node);
      chosen_.push_back(candidate->node);
      visit(slot + 1, quality + gained, score_sum + candidate->detection_score);
      chosen_.pop_back();
    }
  }

  void consider(int quality, double score_sum) {
    const bool better =
        quality > best_quality ||
        (quality == best_quality &&
         (chosen_.size() < best_size_ ||
          (chosen_.size() == best_size_ && score_sum > best_score_sum_)));
    const bool tied = quality == best_quality && chosen_.size() == best_size_ &&
                      score_sum == best_score_sum_;
    if (better) {
      best.clear();
      best_quality = quality;
      best_size_ = chosen_.size();
      best_score_sum_ = score_sum;
    }
    if (better || tied) best.push_back(chosen_);
  }

  const std::vector<std::vector<const AssignmentCandidate*>>& slots_;
  const ActiveEdgeSet& edges_;
  std::vector<std::int64_t> chosen_;
  std::size_t best_size_ = 0;
  double best_score_sum_ = 0.0;
};

}  // namespace

AssignmentChoice selectAssignment(const std::vector<AssignmentCandidate>& candidates,
                                  const ActiveEdgeSet& active_edges, std::mt19937& rng) {
  if (candidates.empty()) return {};
  std::map<std::int64_t, std::vector<const AssignmentCandidate*>> by_slot;
  for (const AssignmentCandidate& candidate : candidates) {
    by_slot[candidate.frame_slot].push_back(&candidate);
  }
  std::vector<std::vector<const AssignmentCandidate*>> slots;
  for (auto& [slot, members] : by_slot) slots.push_back(std::move(members));

  AssignmentEnumerator enumerator(slots, active_edges);
  enumerator.run();
  AssignmentChoice choice;
  choice.quality = enumerator.best_quality;
  choice.tied_candidates = static_cast<int>(enumerator.best.size());
  std::size_t pick = 0;
  if (enumerator.best.size() > 1) {
    pick = std::uniform_int_distribution<std::size_t>(0, enumerator.best.size() - 1)(rng);
  }
  choice.nodes = enumerator.best[pick];
  return choice;
}

}  // namespace ogr3mot
