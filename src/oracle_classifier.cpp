#include "ogr3mot/oracle_classifier.h"

namespace ogr3mot {

void OracleClassifier::classify(const TrackingGraph& graph, GraphScores& scores) {
  const auto same_object = [](std::int64_t a, std::int64_t b) {
    return a >= 0 && a == b ? 1.0F : 0.0F;
  };
  scores.detection.resize(graph.numDetections());
  for (std::size_t i = 0; i < graph.numDetections(); ++i) {
    scores.detection[i] = graph.detection_gt[i] >= 0 ? 1.0F : 0.0F;
  }
  scores.detection_edge.resize(graph.numDetectionEdges());
  for (std::size_t e = 0; e < graph.numDetectionEdges(); ++e) {
    scores.detection_edge[e] = same_object(graph.detection_gt[graph.detection_edge_source[e]],
                                           graph.detection_gt[graph.detection_edge_target[e]]);
  }
  scores.track_edge.resize(graph.numTrackEdges());
  for (std::size_t e = 0; e < graph.numTrackEdges(); ++e) {
    const std::int64_t track = graph.track_node_track[graph.track_edge_track_node[e]];
    scores.track_edge[e] =
        same_object(graph.track_gt[track], graph.detection_gt[graph.track_edge_detection[e]]);
  }
}

}  // namespace ogr3mot
