#include "ogr3mot/assignment_search.h"

#include <algorithm>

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

const AssignmentChoice& AssignmentSearch::select(std::vector<AssignmentCandidate>& candidates,
                                                 const ActiveEdgeSet& active_edges,
                                                 std::mt19937& rng) {
  choice_.nodes.clear();
  choice_.quality = 0;
  choice_.tied_candidates = 1;
  if (candidates.empty()) return choice_;
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const AssignmentCandidate& a, const AssignmentCandidate& b) {
                     return a.frame_slot < b.frame_slot;
                   });
  group_start_.clear();
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (c == 0 || candidates[c].frame_slot != candidates[c - 1].frame_slot)
      group_start_.push_back(c);
  }
  group_start_.push_back(candidates.size());

  edges_ = &active_edges;
  candidates_ = &candidates;
  chosen_.clear();
  best_.clear();
  best_quality_ = -1;
  best_size_ = 0;
  best_score_sum_ = 0.0;
  visit(0, 0, 0.0);  // exhaustive: T is small and the caller caps candidates per slot

  const std::size_t ties = best_.size() / best_size_;
  std::size_t pick = 0;
  if (ties > 1) pick = std::uniform_int_distribution<std::size_t>(0, ties - 1)(rng);
  choice_.nodes.assign(best_.begin() + static_cast<std::ptrdiff_t>(pick * best_size_),
                       best_.begin() + static_cast<std::ptrdiff_t>((pick + 1) * best_size_));
  choice_.quality = best_quality_;
  choice_.tied_candidates = static_cast<int>(ties);
  return choice_;
}

void AssignmentSearch::visit(std::size_t group, int quality, double score_sum) {
  if (group + 1 == group_start_.size()) {
    if (!chosen_.empty()) consider(quality, score_sum);
    return;
  }
  visit(group + 1, quality, score_sum);  // nothing from this slot
  for (std::size_t c = group_start_[group]; c < group_start_[group + 1]; ++c) {
    const AssignmentCandidate& candidate = (*candidates_)[c];
    int gained = 0;
    for (const std::int64_t other : chosen_) gained += edges_->contains(other, candidate.node);
    chosen_.push_back(candidate.node);
    visit(group + 1, quality + gained, score_sum + candidate.detection_score);
    chosen_.pop_back();
  }
}

void AssignmentSearch::consider(int quality, double score_sum) {
  const bool better =
      quality > best_quality_ ||
      (quality == best_quality_ && (chosen_.size() < best_size_ ||
                                    (chosen_.size() == best_size_ && score_sum > best_score_sum_)));
  const bool tied =
      quality == best_quality_ && chosen_.size() == best_size_ && score_sum == best_score_sum_;
  if (better) {
    best_.clear();
    best_quality_ = quality;
    best_size_ = chosen_.size();
    best_score_sum_ = score_sum;
  }
  if (better || tied) best_.insert(best_.end(), chosen_.begin(), chosen_.end());
}

AssignmentChoice selectAssignment(std::vector<AssignmentCandidate> candidates,
                                  const ActiveEdgeSet& active_edges, std::mt19937& rng) {
  AssignmentSearch search;
  return search.select(candidates, active_edges, rng);
}

}  // namespace ogr3mot
