#pragma once

#include <flann/algorithms/dist.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <array>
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
};

// Builds the tracking graph of Sec. 3.1 from the frame window and the active tracks. Detection
// edges come from PCL KD-tree radius searches (the truncation), one tree per class and frame, so
// the cost grows as N log N in detections. Buffers and trees are members, reused frame to frame.
class GraphBuilder {
 public:
  explicit GraphBuilder(GraphBuilderConfig config);

  void build(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
             TrackingGraph& graph);

  const GraphBuilderConfig& config() const { return config_; }

  // Gate of a detection edge between detections of `object_class` dt seconds apart.
  double detectionEdgeGate(ObjectClass object_class, double dt) const;

 private:
  // Compiled in graph_builder.cpp rather than taken precompiled from libpcl_kdtree: there FLANN
  // wraps every single-point search in an OpenMP parallel region, which cost more than the
  // search itself (see docs/benchmarks.md).
  using BevTree = pcl::KdTreeFLANN<pcl::PointXYZ, flann::L2<float>>;
  // The detections of one class in one frame slot.
  struct ClassIndex {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
    std::vector<std::int64_t> node_of_point;
    BevTree tree{false};  // results unsorted by distance: nothing needs that order
  };
  ClassIndex& indexOf(std::size_t class_index, std::size_t slot) {
    return class_index_[slot * kNumObjectClasses + class_index];
  }
  // The detections of one class in `slot` and every later slot: one search per earlier detection
  // finds all its detection edges.
  ClassIndex& laterIndexOf(std::size_t class_index, std::size_t slot) {
    return later_index_[slot * kNumObjectClasses + class_index];
  }

  void addDetectionNodes(const FrameWindow& window, TrackingGraph& graph);
  void addTrackNodes(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
                     TrackingGraph& graph);
  void indexDetections(std::size_t num_slots);
  void addDetectionEdges(TrackingGraph& graph);
  void addDetectionEdge(std::int64_t i, std::int64_t j, TrackingGraph& graph);
  void addTrackEdges(TrackingGraph& graph);

  GraphBuilderConfig config_;
  // Per-node scratch copied from the window for fast access while building edges.
  std::vector<const Detection*> node_detection_;
  std::vector<double> node_time_;
  std::vector<std::int64_t> frame_of_node_;
  std::vector<Box3D> track_node_box_;
  std::vector<ObjectClass> track_node_class_;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  std::vector<ClassIndex> class_index_;  // [slot][class], flattened
  std::vector<ClassIndex> later_index_;  // [slot][class], flattened; slot 0 unused
  std::vector<int> search_indices_;
  std::vector<float> search_distances_;
};

}  // namespace ogr3mot
