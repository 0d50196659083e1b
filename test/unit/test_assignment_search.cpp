// Algorithm 1 (Suppl. A.2) for one track: the update scenarios of the paper's Figure 3 and each
// tie-break. One track, T = 3, two detections per timestep: node id = 2 * slot + k.
#include <gtest/gtest.h>

#include <set>

#include "ogr3mot/assignment_search.h"

using namespace ogr3mot;

namespace {

constexpr std::int64_t node(int slot, int k) {
  return 2 * slot + k;
}

AssignmentCandidate candidate(int slot, int k, double score = 0.5) {
  return {node(slot, k), slot, score};
}

ActiveEdgeSet activeEdges(const std::vector<std::pair<std::int64_t, std::int64_t>>& pairs) {
  std::vector<std::int64_t> source, target;
  std::vector<float> probability;
  for (const auto& [a, b] : pairs) {
    source.push_back(a);
    target.push_back(b);
    probability.push_back(0.9F);
  }
  source.push_back(node(0, 1));  // an inactive edge is never counted
  target.push_back(node(2, 1));
  probability.push_back(0.2F);
  ActiveEdgeSet edges;
  edges.assign(6, source, target, probability, 0.5F);
  return edges;
}

std::vector<std::int64_t> sorted(std::vector<std::int64_t> nodes) {
  std::sort(nodes.begin(), nodes.end());
  return nodes;
}

}  // namespace

// Fig. 3a: active track edges to one detection per step, all three joined by detection edges.
TEST(AssignmentSearch, Figure3aThreeMutuallyJoinedMatchesFormTheAssignment) {
  std::mt19937 rng(0);
  const auto edges =
      activeEdges({{node(0, 0), node(1, 0)}, {node(0, 0), node(2, 0)}, {node(1, 0), node(2, 0)}});
  const AssignmentChoice choice =
      selectAssignment({candidate(0, 0), candidate(1, 0), candidate(2, 0)}, edges, rng);
  EXPECT_EQ(sorted(choice.nodes), (std::vector<std::int64_t>{node(0, 0), node(1, 0), node(2, 0)}));
  EXPECT_EQ(choice.quality, 3);
}

// Fig. 3b: the match of one step is missing: the two-node assignment.
TEST(AssignmentSearch, Figure3bMissingStepGivesTheTwoNodeAssignment) {
  std::mt19937 rng(0);
  const auto edges = activeEdges({{node(0, 0), node(2, 0)}});
  const AssignmentChoice choice = selectAssignment({candidate(0, 0), candidate(2, 0)}, edges, rng);
  EXPECT_EQ(sorted(choice.nodes), (std::vector<std::int64_t>{node(0, 0), node(2, 0)}));
  EXPECT_EQ(choice.quality, 1);
}

// Fig. 3c: two newest detections have active track edges; only one is joined to the earlier
// matches by detection edges, and it wins although the other has the higher score.
TEST(AssignmentSearch, Figure3cTheNewestDetectionJoinedToEarlierMatchesWins) {
  std::mt19937 rng(0);
  const auto edges =
      activeEdges({{node(0, 0), node(1, 0)}, {node(0, 0), node(2, 0)}, {node(1, 0), node(2, 0)}});
  const AssignmentChoice choice = selectAssignment(
      {candidate(0, 0), candidate(1, 0), candidate(2, 0, 0.4), candidate(2, 1, 0.95)}, edges, rng);
  EXPECT_EQ(sorted(choice.nodes), (std::vector<std::int64_t>{node(0, 0), node(1, 0), node(2, 0)}));
  EXPECT_EQ(choice.quality, 3);
}

TEST(AssignmentSearch, EqualQualityPrefersFewerNodes) {
  // No detection edge: Gamma = 0 for every assignment, so a single node wins over the pair, and
  // of the single nodes the higher score.
  std::mt19937 rng(0);
  const auto edges = activeEdges({});
  const AssignmentChoice choice =
      selectAssignment({candidate(0, 0, 0.5), candidate(2, 0, 0.9)}, edges, rng);
  EXPECT_EQ(choice.nodes, (std::vector<std::int64_t>{node(2, 0)}));
  EXPECT_EQ(choice.quality, 0);
}

TEST(AssignmentSearch, EqualQualityAndSizePrefersTheHigherSummedScore) {
  std::mt19937 rng(0);
  const auto edges = activeEdges({{node(1, 0), node(2, 0)}, {node(1, 0), node(2, 1)}});
  const AssignmentChoice choice = selectAssignment(
      {candidate(1, 0, 0.5), candidate(2, 0, 0.6), candidate(2, 1, 0.9)}, edges, rng);
  EXPECT_EQ(sorted(choice.nodes), (std::vector<std::int64_t>{node(1, 0), node(2, 1)}));
  EXPECT_EQ(choice.tied_candidates, 1);
}

TEST(AssignmentSearch, CompleteTiesAreBrokenBySeededRandomChoice) {
  const auto edges = activeEdges({{node(1, 0), node(2, 0)}, {node(1, 0), node(2, 1)}});
  const std::vector<AssignmentCandidate> candidates = {candidate(1, 0, 0.5), candidate(2, 0, 0.7),
                                                       candidate(2, 1, 0.7)};
  std::set<std::int64_t> newest_chosen;
  for (std::uint32_t seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed);
    const AssignmentChoice choice = selectAssignment(candidates, edges, rng);
    EXPECT_EQ(choice.tied_candidates, 2);
    ASSERT_EQ(choice.nodes.size(), 2u);
    newest_chosen.insert(sorted(choice.nodes).back());
    std::mt19937 same_seed(seed);
    EXPECT_EQ(selectAssignment(candidates, edges, same_seed).nodes, choice.nodes);
  }
  EXPECT_EQ(newest_chosen, (std::set<std::int64_t>{node(2, 0), node(2, 1)}));
}

TEST(AssignmentSearch, NoCandidatesGiveNoAssignment) {
  std::mt19937 rng(0);
  EXPECT_TRUE(selectAssignment({}, activeEdges({}), rng).nodes.empty());
}
