#include "ogr3mot/graph_padding.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ogr3mot {

namespace {

// Rows of each kind as the model counts them: from its inputs, not the graph's bookkeeping.
GraphBuckets rowsOf(const TrackingGraph& graph) {
  return {graph.detection_features.size() / kDetectionFeatureDim,
          graph.track_features.size() / kTrackFeatureDim, graph.detection_edge_source.size(),
          graph.track_edge_detection.size()};
}

template <typename T>
void grow(const std::vector<T>& real, std::size_t rows, std::size_t columns, T fill,
          std::vector<T>& out) {
  out.assign(real.begin(), real.end());
  out.resize(rows * columns, fill);
}

}  // namespace

GraphBuckets bucketsFor(const TrackingGraph& graph, std::size_t smallest) {
  const GraphBuckets rows = rowsOf(graph);
  const std::size_t most = *std::max_element(rows.begin(), rows.end());
  std::size_t size = smallest;
  while (size < most + 1) size *= 2;
  return {size, size, size, size};
}

void padGraph(const TrackingGraph& graph, const GraphBuckets& buckets, TrackingGraph& padded) {
  const GraphBuckets rows = rowsOf(graph);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] >= buckets[k]) {
      throw std::invalid_argument("a graph with " + std::to_string(rows[k]) + " rows of kind " +
                                  std::to_string(k) + " does not fit a bucket of " +
                                  std::to_string(buckets[k]) + " (one row is the padding's)");
    }
  }
  const auto [detections, tracks, detection_edges, track_edges] = buckets;
  const auto pad_detection = static_cast<std::int64_t>(rows[0]);
  const auto pad_track = static_cast<std::int64_t>(rows[1]);
  padded.clear();
  padded.num_frames = graph.num_frames;
  grow(graph.detection_features, detections, kDetectionFeatureDim, 0.0F, padded.detection_features);
  grow(graph.track_features, tracks, kTrackFeatureDim, 0.0F, padded.track_features);
  grow(graph.detection_edge_features, detection_edges, kDetectionEdgeFeatureDim, 0.0F,
       padded.detection_edge_features);
  grow(graph.track_edge_features, track_edges, kTrackEdgeFeatureDim, 0.0F,
       padded.track_edge_features);
  grow(graph.detection_edge_source, detection_edges, 1, pad_detection,
       padded.detection_edge_source);
  grow(graph.detection_edge_target, detection_edges, 1, pad_detection,
       padded.detection_edge_target);
  grow(graph.track_edge_track_node, track_edges, 1, pad_track, padded.track_edge_track_node);
  grow(graph.track_edge_detection, track_edges, 1, pad_detection, padded.track_edge_detection);
}

}  // namespace ogr3mot
