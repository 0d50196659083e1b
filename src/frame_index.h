#pragma once

#include <flann/algorithms/dist.h>
#include <pcl/point_types.h>
#include <pcl/search/flann_search.h>

#include <array>
#include <cstdint>
#include <vector>

#include "ogr3mot/frame_window.h"
#include "ogr3mot/object_class.h"

namespace ogr3mot {

// What the graph builder keeps of one window frame while the frame stays in the window: its
// detection node features, one bird's-eye KD-tree per class, and its detection edges to the
// frames before it. All are computed once, when the frame arrives, instead of once per graph
// (T times); none of them depends on the graph's centre.
class FrameIndex {
 public:
  // PCL's FLANN KD-tree (KDTreeSingleIndex) behind PCL's batched search: one call answers a
  // whole query cloud, where single-point searches allocate result buffers per query (a quarter
  // of the step went to malloc). Compiled in frame_index.cpp rather than taken precompiled from
  // libpcl_search, where FLANN runs every search in an OpenMP parallel region.
  using BevTree = pcl::search::FlannSearch<pcl::PointXYZ, flann::L2<float>>;

  // The detections of one class: their bird's-eye points and their tree.
  struct ClassPoints {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::vector<std::int32_t> detection;  // the detection (index in the frame) of each point
    BevTree tree{false};                  // unsorted results: nothing needs distance order
  };

  // Detection edges from one earlier frame to this one, in detection indices of the two frames.
  struct EdgesFrom {
    std::uint64_t earlier_uid = 0;
    std::vector<std::int32_t> earlier;
    std::vector<std::int32_t> later;
    std::vector<float> features;  // kDetectionEdgeFeatureDim per edge
  };

  // Indexes `frame` afresh: node features, points and trees; forgets the edges of the frame
  // indexed before. Buffers keep their capacity.
  void reset(const WindowFrame& frame, bool use_velocity);

  std::uint64_t uid() const { return uid_; }
  // kDetectionFeatureDim per detection with the position entries (0-2) left zero: the builder
  // writes them relative to each graph's centre.
  const std::vector<float>& nodeFeatures() const { return node_features_; }
  const ClassPoints& points(std::size_t class_index) const { return classes_[class_index]; }

  // The edges from the earlier frame `earlier_uid`, or nullptr when they were never searched.
  const EdgesFrom* edgesFrom(std::uint64_t earlier_uid) const;
  // An empty edge set from `earlier_uid`, to fill.
  EdgesFrom& startEdgesFrom(std::uint64_t earlier_uid);

  static pcl::PointXYZ bevPoint(const Eigen::Vector3d& center) {
    return {static_cast<float>(center.x()), static_cast<float>(center.y()), 0.0F};
  }

 private:
  std::uint64_t uid_ = 0;
  std::vector<float> node_features_;
  std::array<ClassPoints, kNumObjectClasses> classes_;
  std::vector<EdgesFrom> edges_;
  std::size_t num_edge_sets_ = 0;  // edges_ beyond this are spare capacity
};

}  // namespace ogr3mot
