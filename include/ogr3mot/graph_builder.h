#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "ogr3mot/frame_index.h"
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

  void build(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
             TrackingGraph& graph);

  const GraphBuilderConfig& config() const { return config_; }
  // Edges cut by max_edges_per_node since construction.
  std::uint64_t droppedEdges() const { return dropped_edges_; }

  // Gate of a detection edge between detections of `object_class` dt seconds apart.
  double detectionEdgeGate(ObjectClass object_class, double dt) const;

 private:
  using Neighbours = std::vector<pcl::Indices>;  // per query point, indices into a tree's cloud
  // The track nodes of one class in one frame slot, queried together against each detection
  // class they may join.
  struct TrackNodeGroup {
    pcl::PointCloud<pcl::PointXYZ> points;
    std::array<Neighbours, kNumObjectClasses> neighbours;  // by detection class
  };
  TrackNodeGroup& groupOf(std::size_t class_index, std::size_t slot) {
    return track_groups_[slot * kNumObjectClasses + class_index];
  }

  void indexWindow(const FrameWindow& window);
  FrameIndex& indexOf(const WindowFrame& frame, const FrameWindow& window);
  const FrameIndex::EdgesFrom& edgesBetween(const FrameWindow& window, std::size_t earlier,
                                            std::size_t later);
  void searchDetectionEdges(const WindowFrame& earlier, const FrameIndex& earlier_index,
                            const WindowFrame& later, FrameIndex& later_index);
  void addDetectionNodes(const FrameWindow& window, TrackingGraph& graph);
  void addTrackNodes(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
                     TrackingGraph& graph);
  void addDetectionEdges(const FrameWindow& window, TrackingGraph& graph);
  bool joinsTrackEdge(ObjectClass track_class, std::size_t detection_class) const;
  void searchTrackEdges(std::size_t num_slots);
  void addTrackEdges(TrackingGraph& graph);
  // Cuts each point's neighbours beyond max_edges_per_node to the nearest ones.
  void keepNearest(Neighbours& neighbours, const std::vector<std::vector<float>>& squared_distances);

  GraphBuilderConfig config_;
  // One per frame of the window and spare ones to reuse; a deque so references stay valid.
  std::deque<FrameIndex> frame_indices_;
  std::vector<FrameIndex*> slot_index_;         // the index of each window slot
  std::vector<std::int64_t> slot_first_node_;  // the first detection node of each slot
  std::vector<const Detection*> node_detection_;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  std::vector<Box3D> track_node_box_;
  std::vector<ObjectClass> track_node_class_;
  std::vector<std::size_t> track_node_row_;    // the node's point in its TrackNodeGroup
  std::vector<TrackNodeGroup> track_groups_;   // [slot][class], flattened
  Neighbours neighbours_;
  std::vector<std::vector<float>> squared_distances_;
  std::vector<std::size_t> nearest_;  // scratch of keepNearest
  std::uint64_t dropped_edges_ = 0;
};

}  // namespace ogr3mot
