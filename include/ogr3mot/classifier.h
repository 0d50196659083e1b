#pragma once

#include <string>

#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

// Assigns every detection node, detection edge and track edge of a graph the probability that it
// is active (Sec. 3.2 "Classification"). Implementations: NmpClassifier (the learned model),
// OracleClassifier (ground truth) and HeuristicClassifier (normalised distances).
class Classifier {
 public:
  virtual ~Classifier() = default;
  virtual void classify(const TrackingGraph& graph, GraphScores& scores) = 0;
  // What a report names the classifier's parameters by: the SHA-256 of a learned model's
  // weights (hex), "" for the parameter-free classifiers.
  virtual std::string weightsDigest() const { return {}; }
  // Where it runs: "cpu", or "cuda:0 (<GPU name>)" for a model on the GPU (a config asking for
  // cuda on a machine without one gets "cpu": the fallback is visible here).
  virtual std::string computeDevice() const { return "cpu"; }

  GraphScores classify(const TrackingGraph& graph) {
    GraphScores scores;
    classify(graph, scores);
    return scores;
  }
};

}  // namespace ogr3mot
