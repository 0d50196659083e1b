#pragma once

#include "ogr3mot/classifier.h"
#include "ogr3mot/graph_builder.h"

namespace ogr3mot {

struct HeuristicClassifierConfig {
  // A detection is active when its score reaches this.
  double min_active_score = 0.3;
};

// Runs the tracker without a model: probabilities from distances normalised by the graph's own
// gates. Detection edge: 1 - r / gate(dt), where r is the constant-velocity residual (the smaller
// of the forward and backward one) when the detector gives velocity, else the planar distance.
// Track edge: 1 - |p_k - p_i| / track_edge_gate. Detection: 0.5 + (score - min_active_score).
// All clamped to [0, 1], so an element is active (>= 0.5) within half its gate.
class HeuristicClassifier : public Classifier {
 public:
  HeuristicClassifier(GraphBuilderConfig graph_config, HeuristicClassifierConfig config);

  using Classifier::classify;
  void classify(const TrackingGraph& graph, GraphScores& scores) override;

 private:
  GraphBuilderConfig graph_config_;
  HeuristicClassifierConfig config_;
};

}  // namespace ogr3mot
