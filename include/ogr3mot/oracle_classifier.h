#pragma once

#include "ogr3mot/classifier.h"

namespace ogr3mot {

// Scores from ground-truth instance ids: a detection is active when it was matched to an object,
// a detection edge when both ends are the same object, a track edge when the detection is the
// track's object (the majority object of its matched detections). An upper bound for the track
// updater and its test double.
class OracleClassifier : public Classifier {
 public:
  using Classifier::classify;
  void classify(const TrackingGraph& graph, GraphScores& scores) override;
};

}  // namespace ogr3mot
