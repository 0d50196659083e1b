#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

std::size_t GraphScores::replaceInvalid() {
  std::size_t replaced = 0;
  for (std::vector<float>* scores : {&detection, &detection_edge, &track_edge}) {
    for (float& score : *scores) {
      if (score >= 0.0F && score <= 1.0F) continue;  // false for NaN too
      score = 0.0F;
      ++replaced;
    }
  }
  return replaced;
}

void TrackingGraph::clear() {
  num_frames = 0;
  detection_features.clear();
  detection_frame.clear();
  detection_refs.clear();
  detection_score.clear();
  detection_gt.clear();
  track_features.clear();
  track_node_track.clear();
  track_node_frame.clear();
  track_ids.clear();
  track_gt.clear();
  detection_edge_source.clear();
  detection_edge_target.clear();
  detection_edge_features.clear();
  track_edge_track_node.clear();
  track_edge_detection.clear();
  track_edge_features.clear();
}

}  // namespace ogr3mot
