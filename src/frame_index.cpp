#include "frame_index.h"

#include <cmath>
#include <pcl/search/impl/flann_search.hpp>

#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

namespace {

// Detection node features of Sec. 3.1 (layout in tracking_graph.h) except the position.
void writeNodeFeatures(const Detection& detection, const Eigen::Vector3d& ego_position,
                       bool use_velocity, float* f) {
  const bool velocity = use_velocity && detection.has_velocity;
  f[0] = f[1] = f[2] = 0.0F;
  f[3] = static_cast<float>(detection.box.width);
  f[4] = static_cast<float>(detection.box.length);
  f[5] = static_cast<float>(detection.box.height);
  f[6] = velocity ? static_cast<float>(detection.velocity.x()) : 0.0F;
  f[7] = velocity ? static_cast<float>(detection.velocity.y()) : 0.0F;
  f[8] = static_cast<float>(std::sin(detection.box.yaw));
  f[9] = static_cast<float>(std::cos(detection.box.yaw));
  writeOneHot(detection.object_class, f + 10);
  f[17] = static_cast<float>(detection.score);
  f[18] = static_cast<float>((detection.box.center - ego_position).head<2>().norm());
}
static_assert(kDetectionFeatureDim == 19, "writeNodeFeatures follows the layout of version 1");

}  // namespace

void FrameIndex::reset(const WindowFrame& frame, bool use_velocity) {
  uid_ = frame.uid;
  num_edge_sets_ = 0;
  node_features_.resize(frame.detections.size() * kDetectionFeatureDim);
  for (ClassPoints& points : classes_) {
    points.cloud->clear();
    points.detection.clear();
  }
  for (std::size_t i = 0; i < frame.detections.size(); ++i) {
    const Detection& detection = frame.detections[i];
    writeNodeFeatures(detection, frame.ego_position, use_velocity,
                      node_features_.data() + i * kDetectionFeatureDim);
    ClassPoints& points = classes_[classIndex(detection.object_class)];
    points.cloud->push_back(bevPoint(detection.box.center));
    points.detection.push_back(static_cast<std::int32_t>(i));
  }
  for (ClassPoints& points : classes_) {
    if (!points.cloud->empty()) points.tree.setInputCloud(points.cloud);
  }
}

const FrameIndex::EdgesFrom* FrameIndex::edgesFrom(std::uint64_t earlier_uid) const {
  for (std::size_t k = 0; k < num_edge_sets_; ++k) {
    if (edges_[k].earlier_uid == earlier_uid) return &edges_[k];
  }
  return nullptr;
}

FrameIndex::EdgesFrom& FrameIndex::startEdgesFrom(std::uint64_t earlier_uid) {
  if (num_edge_sets_ == edges_.size()) edges_.emplace_back();
  EdgesFrom& edges = edges_[num_edge_sets_++];
  edges.earlier_uid = earlier_uid;
  edges.earlier.clear();
  edges.later.clear();
  edges.features.clear();
  return edges;
}

}  // namespace ogr3mot

template class pcl::search::FlannSearch<pcl::PointXYZ, flann::L2<float>>;
