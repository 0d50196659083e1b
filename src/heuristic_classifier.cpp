#include "ogr3mot/heuristic_classifier.h"

#include <algorithm>
#include <cmath>

namespace ogr3mot {

namespace {

ObjectClass classOfRow(const std::vector<float>& features, std::size_t row, int dim, int offset) {
  const float* one_hot = features.data() + row * dim + offset;
  const auto hot = std::max_element(one_hot, one_hot + kNumObjectClasses) - one_hot;
  return static_cast<ObjectClass>(hot);
}

float unitClamp(double value) {
  return static_cast<float>(std::clamp(value, 0.0, 1.0));
}

}  // namespace

HeuristicClassifier::HeuristicClassifier(GraphBuilderConfig graph_config,
                                         HeuristicClassifierConfig config)
    : graph_config_(graph_config), config_(config) {}

void HeuristicClassifier::classify(const TrackingGraph& graph, GraphScores& scores) {
  scores.detection.resize(graph.numDetections());
  for (std::size_t i = 0; i < graph.numDetections(); ++i) {
    scores.detection[i] = unitClamp(0.5 + graph.detection_score[i] - config_.min_active_score);
  }

  scores.detection_edge.resize(graph.numDetectionEdges());
  for (std::size_t e = 0; e < graph.numDetectionEdges(); ++e) {
    const float* f = graph.detection_edge_features.data() + e * kDetectionEdgeFeatureDim;
    const double dt = f[0];
    const double residual = graph_config_.use_velocity
                                ? std::min(std::hypot(f[7], f[8]), std::hypot(f[9], f[10]))
                                : std::hypot(f[1], f[2]);
    const ObjectClass object_class = classOfRow(
        graph.detection_features, static_cast<std::size_t>(graph.detection_edge_source[e]),
        kDetectionFeatureDim, kDetectionClassColumn);
    const ClassGate& gate = graph_config_.gates[classIndex(object_class)];
    scores.detection_edge[e] =
        unitClamp(1.0 - residual / (gate.max_speed * dt + gate.detection_margin));
  }

  scores.track_edge.resize(graph.numTrackEdges());
  for (std::size_t e = 0; e < graph.numTrackEdges(); ++e) {
    const double distance = graph.track_edge_features[e * kTrackEdgeFeatureDim];
    const ObjectClass object_class =
        classOfRow(graph.track_features, static_cast<std::size_t>(graph.track_edge_track_node[e]),
                   kTrackFeatureDim, kTrackClassColumn);
    const double gate = graph_config_.gates[classIndex(object_class)].track_edge_gate;
    scores.track_edge[e] = unitClamp(1.0 - distance / gate);
  }
}

}  // namespace ogr3mot
