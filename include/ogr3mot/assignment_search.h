#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace ogr3mot {

// Active detection edges of a graph, as a sorted list of node pairs for O(log E) lookups.
class ActiveEdgeSet {
 public:
  void assign(std::size_t num_nodes, const std::vector<std::int64_t>& source,
              const std::vector<std::int64_t>& target, const std::vector<float>& probability,
              float threshold);
  bool contains(std::int64_t a, std::int64_t b) const;

 private:
  std::int64_t key(std::int64_t a, std::int64_t b) const;
  std::size_t num_nodes_ = 0;
  std::vector<std::int64_t> keys_;
};

// One candidate detection node of a track: joined to one of its track nodes by an active track
// edge (Sec. 3.2, C_D,n).
struct AssignmentCandidate {
  std::int64_t node = 0;
  std::int64_t frame_slot = 0;
  double detection_score = 0.0;
};

// Algorithm 1, lines 4-22, for one track: among all non-empty assignments (at most one candidate
// per frame slot), the one with the most active detection edges inside it (quality Gamma); ties
// go to fewer nodes, then to the highest summed detection score, then to a random choice from
// `rng`. The chosen nodes are empty when there are no candidates.
struct AssignmentChoice {
  std::vector<std::int64_t> nodes;
  int quality = 0;
  int tied_candidates = 1;  // how many assignments were left for the random choice
};

// Runs that search with buffers kept between calls, so a frame's searches allocate nothing.
class AssignmentSearch {
 public:
  // Reorders `candidates` (by frame slot).
  const AssignmentChoice& select(std::vector<AssignmentCandidate>& candidates,
                                 const ActiveEdgeSet& active_edges, std::mt19937& rng);

 private:
  void visit(std::size_t group, int quality, double score_sum);
  void consider(int quality, double score_sum);

  const ActiveEdgeSet* edges_ = nullptr;
  const std::vector<AssignmentCandidate>* candidates_ = nullptr;
  std::vector<std::size_t> group_start_;  // candidates of one slot are [start[g], start[g + 1])
  std::vector<std::int64_t> chosen_;
  std::vector<std::int64_t> best_;  // tied best assignments, each best_size_ long
  int best_quality_ = -1;
  std::size_t best_size_ = 0;
  double best_score_sum_ = 0.0;
  AssignmentChoice choice_;
};

// Convenience for one-off calls (tests): a fresh search.
AssignmentChoice selectAssignment(std::vector<AssignmentCandidate> candidates,
                                  const ActiveEdgeSet& active_edges, std::mt19937& rng);

}  // namespace ogr3mot
