#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ogr3mot {

// Version of the feature layout below. An exported model records the version it was trained on
// and the C++ loader refuses a model of another version.
inline constexpr int kFeatureSchemaVersion = 1;

// Detection node features (paper Sec. 3.1 "Detection nodes"), in this order:
//   0-2  position relative to the mean of all detections in the graph (x, y, z)
//   3-5  size (width, length, height)
//   6-7  velocity (vx, vy); zero when the schema's velocity flag is off
//   8-9  sin(yaw), cos(yaw)
//   10-16 one-hot class (ObjectClass order)
//   17   detection score
//   18   distance to the ego vehicle (xy)
inline constexpr int kDetectionFeatureDim = 19;
// Track node features (Sec. 3.1 "Track nodes"): position (3, same centring), size (3),
// sin/cos yaw (2), one-hot class (7).
inline constexpr int kTrackFeatureDim = 15;
// Detection edge features, edge from the earlier node i to the later node j (Sec. 3.1
// "Detection edges"):
//   0    time difference t_j - t_i (s)
//   1-3  position difference p_j - p_i
//   4-6  size difference s_j - s_i
//   7-8  p_j - (p_i + v_i dt) in xy: j against i's constant-velocity forward prediction
//   9-10 p_i - (p_j - v_j dt) in xy: i against j's constant-velocity backward prediction
inline constexpr int kDetectionEdgeFeatureDim = 11;
// Track edge features (Sec. 3.1 "Track edges"): |p_k - p_i|, |s_k - s_i|, |wrap(yaw_k - yaw_i)|.
inline constexpr int kTrackEdgeFeatureDim = 3;
// First column of the one-hot class in detection and track node features.
inline constexpr int kDetectionClassColumn = 10;
inline constexpr int kTrackClassColumn = 8;

// The NMP model's eight inputs (TrackingGraph members), in the order of its forward's arguments.
// The bindings export them; scripts/ogr3mot_tools/nmp.py's MODEL_INPUTS must equal them
// (test/python/test_contract.py).
inline constexpr std::array<const char*, 8> kModelInputNames = {
    "detection_features",    "track_features",        "detection_edge_features",
    "track_edge_features",   "detection_edge_source", "detection_edge_target",
    "track_edge_track_node", "track_edge_detection"};

// Where a detection node comes from: the frame's sequence number in the tracker's stream and the
// detection's index in that frame.
struct DetectionRef {
  std::int64_t frame_sequence = 0;
  std::int32_t index = 0;
  bool operator==(const DetectionRef& other) const {
    return frame_sequence == other.frame_sequence && index == other.index;
  }
};

// The graph of Sec. 3.1 as flat arrays that a model reads without conversion: features row-major
// (float32), index arrays int64. Frame slots run 0..T-1, oldest to newest.
struct TrackingGraph {
  int num_frames = 0;  // T of this graph (fewer at the stream's start)

  // Detection nodes.
  std::vector<float> detection_features;      // N_D x kDetectionFeatureDim
  std::vector<std::int64_t> detection_frame;  // N_D, frame slot
  std::vector<DetectionRef> detection_refs;   // N_D
  std::vector<double> detection_score;        // N_D, raw detector score (tie-breaks)
  std::vector<std::int64_t> detection_gt;     // N_D, ground-truth id or -1

  // Track nodes: one per track per frame slot from the track's birth on.
  std::vector<float> track_features;           // N_T x kTrackFeatureDim
  std::vector<std::int64_t> track_node_track;  // N_T, index into track_ids
  std::vector<std::int64_t> track_node_frame;  // N_T, frame slot
  std::vector<std::uint32_t> track_ids;        // tracks in the graph
  std::vector<std::int64_t> track_gt;          // per track, ground-truth id or -1

  // Detection edges, source is the earlier detection.
  std::vector<std::int64_t> detection_edge_source;  // E_DD
  std::vector<std::int64_t> detection_edge_target;  // E_DD
  std::vector<float> detection_edge_features;       // E_DD x kDetectionEdgeFeatureDim

  // Track edges between a track node and a detection of the same frame slot.
  std::vector<std::int64_t> track_edge_track_node;  // E_TD
  std::vector<std::int64_t> track_edge_detection;   // E_TD
  std::vector<float> track_edge_features;           // E_TD x kTrackEdgeFeatureDim

  std::size_t numDetections() const { return detection_frame.size(); }
  std::size_t numTrackNodes() const { return track_node_track.size(); }
  std::size_t numDetectionEdges() const { return detection_edge_source.size(); }
  std::size_t numTrackEdges() const { return track_edge_track_node.size(); }

  // Empties every array but keeps their capacity, so a steady stream allocates nothing.
  void clear();
};

// Classifier output: the probability that each element is active (Sec. 3.2 "Classification").
struct GraphScores {
  std::vector<float> detection;       // N_D
  std::vector<float> detection_edge;  // E_DD
  std::vector<float> track_edge;      // E_TD

  // Sets every score that is not a probability (NaN, inf, outside [0, 1]: a broken model) to 0,
  // i.e. inactive; returns how many there were.
  std::size_t replaceInvalid();
};

}  // namespace ogr3mot
