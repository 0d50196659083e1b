#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "ogr3mot/frame_window.h"
#include "ogr3mot/object_class.h"
#include "ogr3mot/track_record.h"
#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

// Graph truncation of one class, in seconds and metres so one config serves any frame rate.
struct ClassGate {
  // Fastest plausible speed (m/s): detections dt apart are joined only within
  // max_speed * dt + detection_margin (bird's-eye distance).
  double max_speed = 20.0;
  double detection_margin = 2.0;  // detection noise allowance (m)
  // Track node <-> detection distance limit (m), when gate_track_edges is on.
  double track_edge_gate = 5.0;
};

struct GraphBuilderConfig {
  std::array<ClassGate, kNumObjectClasses> gates{};
  // Off for detectors without velocity (PointRCNN): velocity features are zero and the
  // constant-velocity edge features use zero velocity.
  bool use_velocity = true;
  // Our additions to the paper, both on by default (nuScenes forbids class changes):
  bool track_edges_same_class_only = true;
  bool gate_track_edges = true;
  // false: the MPN baseline (Sec. 4.2): no track nodes and no track edges; the graph still
  // lists its tracks (track_ids, track_gt) for the updater and the labels.
  bool use_track_nodes = true;
  // Budget (docs/reliability.md): a detection or track node keeps at most this many edges to one
  // other frame, the nearest; the default cuts nothing on normal input.
  std::size_t max_edges_per_node = 64;
};

// Builds the tracking graph of Sec. 3.1 from the frame window and the active tracks. Detection
// and track edges come from PCL KD-tree radius searches (the truncation), one tree per class and
// frame, so the cost grows as N log N in detections. What depends only on one frame (node
// features, trees) or on two (the detection edges between them) is computed once, when the
// newer frame arrives, and kept in a FrameIndex while both stay in the window; each graph adds
// the centring, the track nodes and the track edges. Buffers are members, reused frame to frame.
class GraphBuilder {
 public:
  explicit GraphBuilder(GraphBuilderConfig config);
  ~GraphBuilder();
  GraphBuilder(GraphBuilder&&) noexcept;
  GraphBuilder& operator=(GraphBuilder&&) noexcept;

  void build(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
             TrackingGraph& graph);

  const GraphBuilderConfig& config() const;
  // Edges cut by max_edges_per_node since construction.
  std::uint64_t droppedEdges() const;

  // Gate of a detection edge between detections of `object_class` dt seconds apart.
  double detectionEdgeGate(ObjectClass object_class, double dt) const;

 private:
  class Impl;  // the frame indices, KD-trees and buffers (PCL), defined in graph_builder.cpp
  std::unique_ptr<Impl> impl_;
};

}  // namespace ogr3mot
