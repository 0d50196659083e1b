#include "ogr3mot/graph_builder.h"

#include <pcl/kdtree/impl/kdtree_flann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ogr3mot {

namespace {

void appendOneHot(std::vector<float>& features, ObjectClass object_class) {
  for (std::size_t c = 0; c < kNumObjectClasses; ++c) {
    features.push_back(c == classIndex(object_class) ? 1.0F : 0.0F);
  }
}

void appendBox(std::vector<float>& features, const Box3D& box, const Eigen::Vector3d& center) {
  const Eigen::Vector3d position = box.center - center;
  features.insert(features.end(), {static_cast<float>(position.x()),
                                   static_cast<float>(position.y()),
                                   static_cast<float>(position.z()),
                                   static_cast<float>(box.width), static_cast<float>(box.length),
                                   static_cast<float>(box.height)});
}

Eigen::Vector3d sizeOf(const Box3D& box) { return {box.width, box.length, box.height}; }

float planarDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return static_cast<float>((a - b).head<2>().norm());
}

}  // namespace

GraphBuilder::GraphBuilder(GraphBuilderConfig config) : config_(std::move(config)) {}

double GraphBuilder::detectionEdgeGate(ObjectClass object_class, double dt) const {
  const ClassGate& gate = config_.gates[classIndex(object_class)];
  return gate.max_speed * std::abs(dt) + gate.detection_margin;
}

void GraphBuilder::build(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
                         TrackingGraph& graph) {
  graph.clear();
  graph.num_frames = static_cast<int>(window.size());
  addDetectionNodes(window, graph);
  addTrackNodes(window, tracks, graph);
  indexDetections(window.size());
  addDetectionEdges(graph);
  addTrackEdges(graph);
}

void GraphBuilder::addDetectionNodes(const FrameWindow& window, TrackingGraph& graph) {
  node_detection_.clear();
  node_time_.clear();
  frame_of_node_.clear();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t slot = 0; slot < window.size(); ++slot) {
    const WindowFrame& frame = window.at(slot);
    for (std::size_t i = 0; i < frame.detections.size(); ++i) {
      const Detection& detection = frame.detections[i];
      node_detection_.push_back(&detection);
      node_time_.push_back(frame.timestamp);
      frame_of_node_.push_back(static_cast<std::int64_t>(slot));
      sum += detection.box.center;
      graph.detection_frame.push_back(static_cast<std::int64_t>(slot));
      graph.detection_refs.push_back({frame.sequence, static_cast<std::int32_t>(i)});
      graph.detection_score.push_back(detection.score);
      graph.detection_gt.push_back(detection.gt_instance_id.value_or(-1));
    }
  }
  // Sec. 3.1: positions are given in a frame centred at the mean of all detections in the graph.
  center_ = node_detection_.empty() ? Eigen::Vector3d::Zero()
                                    : Eigen::Vector3d(sum / node_detection_.size());
  for (std::size_t node = 0; node < node_detection_.size(); ++node) {
    const Detection& detection = *node_detection_[node];
    const WindowFrame& frame = window.at(static_cast<std::size_t>(graph.detection_frame[node]));
    std::vector<float>& f = graph.detection_features;
    appendBox(f, detection.box, center_);
    const bool velocity = config_.use_velocity && detection.has_velocity;
    f.push_back(velocity ? static_cast<float>(detection.velocity.x()) : 0.0F);
    f.push_back(velocity ? static_cast<float>(detection.velocity.y()) : 0.0F);
    f.push_back(static_cast<float>(std::sin(detection.box.yaw)));
    f.push_back(static_cast<float>(std::cos(detection.box.yaw)));
    appendOneHot(f, detection.object_class);
    f.push_back(static_cast<float>(detection.score));
    f.push_back(planarDistance(detection.box.center, frame.ego_position));
  }
}

void GraphBuilder::addTrackNodes(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
                                 TrackingGraph& graph) {
  track_node_box_.clear();
  track_node_class_.clear();
  if (window.empty()) return;
  const std::size_t newest = window.size() - 1;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const TrackRecord& track = tracks[t];
    graph.track_ids.push_back(track.id);
    graph.track_gt.push_back(track.gtIdentity());
    if (!config_.use_track_nodes) continue;
    for (std::size_t slot = 0; slot <= newest; ++slot) {
      const Box3D* box = nullptr;
      if (slot == newest) {
        box = &track.predicted;  // the newest node is the Kalman prediction
      } else {
        const std::int64_t sequence = window.at(slot).sequence;
        for (const BoxAtFrame& past : track.history) {
          if (past.frame_sequence == sequence) box = &past.box;
        }
      }
      if (box == nullptr) continue;  // the track did not exist yet at this frame
      graph.track_node_track.push_back(static_cast<std::int64_t>(t));
      graph.track_node_frame.push_back(static_cast<std::int64_t>(slot));
      track_node_box_.push_back(*box);
      track_node_class_.push_back(track.object_class);
      appendBox(graph.track_features, *box, center_);
      graph.track_features.push_back(static_cast<float>(std::sin(box->yaw)));
      graph.track_features.push_back(static_cast<float>(std::cos(box->yaw)));
      appendOneHot(graph.track_features, track.object_class);
    }
  }
}

namespace {
template <typename Index>
void resetIndices(std::vector<Index>& indices, std::size_t size) {
  if (indices.size() < size) indices.resize(size);
  for (Index& index : indices) {
    if (!index.cloud) index.cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    index.cloud->clear();
    index.node_of_point.clear();
  }
}
}  // namespace

void GraphBuilder::indexDetections(std::size_t num_slots) {
  resetIndices(class_index_, num_slots * kNumObjectClasses);
  resetIndices(later_index_, num_slots * kNumObjectClasses);
  for (std::size_t node = 0; node < node_detection_.size(); ++node) {
    const Detection& detection = *node_detection_[node];
    // Bird's-eye search: the gate is a planar speed limit.
    const pcl::PointXYZ point(static_cast<float>(detection.box.center.x()),
                              static_cast<float>(detection.box.center.y()), 0.0F);
    const std::size_t c = classIndex(detection.object_class);
    const auto slot = static_cast<std::size_t>(frame_of_node_[node]);
    ClassIndex& index = indexOf(c, slot);
    index.cloud->push_back(point);
    index.node_of_point.push_back(static_cast<std::int64_t>(node));
    for (std::size_t from = 1; from <= slot && from + 1 < num_slots; ++from) {
      ClassIndex& later = laterIndexOf(c, from);
      later.cloud->push_back(point);
      later.node_of_point.push_back(static_cast<std::int64_t>(node));
    }
  }
  for (std::size_t slot = 0; slot < num_slots; ++slot) {
    for (std::size_t c = 0; c < kNumObjectClasses; ++c) {
      ClassIndex& index = indexOf(c, slot);
      if (!index.cloud->empty()) index.tree.setInputCloud(index.cloud);
      ClassIndex& later = laterIndexOf(c, slot);
      if (!later.cloud->empty()) later.tree.setInputCloud(later.cloud);
    }
  }
}

void GraphBuilder::addDetectionEdges(TrackingGraph& graph) {
  const auto num_slots = static_cast<std::size_t>(graph.num_frames);
  if (num_slots < 2) return;
  const double newest_time = node_time_.empty() ? 0.0 : node_time_.back();
  for (std::size_t c = 0; c < kNumObjectClasses; ++c) {
    const auto object_class = static_cast<ObjectClass>(c);
    for (std::size_t earlier = 0; earlier + 1 < num_slots; ++earlier) {
      const ClassIndex& sources = indexOf(c, earlier);
      // The detections of all later slots; for the second newest slot that is the newest alone.
      ClassIndex& targets = earlier + 2 < num_slots ? laterIndexOf(c, earlier + 1)
                                                    : indexOf(c, num_slots - 1);
      if (sources.cloud->empty() || targets.cloud->empty()) continue;
      const double earlier_time = node_time_[static_cast<std::size_t>(sources.node_of_point[0])];
      // The widest gate (to the newest frame) plus slack for float rounding in the tree; each
      // pair's own gate is checked in addDetectionEdge.
      const double radius = detectionEdgeGate(object_class, newest_time - earlier_time) + 1e-3;
      for (std::size_t point = 0; point < sources.cloud->size(); ++point) {
        targets.tree.radiusSearch((*sources.cloud)[point], radius, search_indices_,
                                  search_distances_);
        const std::int64_t i = sources.node_of_point[point];
        for (const int neighbour : search_indices_) {
          const std::int64_t j = targets.node_of_point[static_cast<std::size_t>(neighbour)];
          addDetectionEdge(i, j, graph);
        }
      }
    }
  }
}

void GraphBuilder::addDetectionEdge(std::int64_t i, std::int64_t j, TrackingGraph& graph) {
  const Detection& a = *node_detection_[static_cast<std::size_t>(i)];
  const Detection& b = *node_detection_[static_cast<std::size_t>(j)];
  const Eigen::Vector3d dp = b.box.center - a.box.center;
  const double dt = node_time_[static_cast<std::size_t>(j)] - node_time_[static_cast<std::size_t>(i)];
  if (dp.head<2>().norm() > detectionEdgeGate(a.object_class, dt)) return;
  const bool velocity = config_.use_velocity;
  const Eigen::Vector2d va = velocity && a.has_velocity ? a.velocity : Eigen::Vector2d::Zero();
  const Eigen::Vector2d vb = velocity && b.has_velocity ? b.velocity : Eigen::Vector2d::Zero();
  const Eigen::Vector3d ds = sizeOf(b.box) - sizeOf(a.box);
  const Eigen::Vector2d forward = dp.head<2>() - va * dt;
  const Eigen::Vector2d backward = -dp.head<2>() + vb * dt;
  graph.detection_edge_source.push_back(i);
  graph.detection_edge_target.push_back(j);
  graph.detection_edge_features.insert(
      graph.detection_edge_features.end(),
      {static_cast<float>(dt), static_cast<float>(dp.x()), static_cast<float>(dp.y()),
       static_cast<float>(dp.z()), static_cast<float>(ds.x()), static_cast<float>(ds.y()),
       static_cast<float>(ds.z()), static_cast<float>(forward.x()), static_cast<float>(forward.y()),
       static_cast<float>(backward.x()), static_cast<float>(backward.y())});
}

void GraphBuilder::addTrackEdges(TrackingGraph& graph) {
  for (std::size_t k = 0; k < track_node_box_.size(); ++k) {
    const Box3D& box = track_node_box_[k];
    const ObjectClass track_class = track_node_class_[k];
    const double gate = config_.gate_track_edges
                            ? config_.gates[classIndex(track_class)].track_edge_gate
                            : std::numeric_limits<float>::max();
    const pcl::PointXYZ query(static_cast<float>(box.center.x()),
                              static_cast<float>(box.center.y()), 0.0F);
    const auto slot = static_cast<std::size_t>(graph.track_node_frame[k]);
    for (std::size_t c = 0; c < kNumObjectClasses; ++c) {
      if (config_.track_edges_same_class_only && c != classIndex(track_class)) continue;
      ClassIndex& index = indexOf(c, slot);
      if (index.cloud->empty()) continue;
      index.tree.radiusSearch(query, gate, search_indices_, search_distances_);
      for (const int point : search_indices_) {
        const std::int64_t i = index.node_of_point[static_cast<std::size_t>(point)];
        const Box3D& detection_box = node_detection_[i]->box;
        graph.track_edge_track_node.push_back(static_cast<std::int64_t>(k));
        graph.track_edge_detection.push_back(i);
        graph.track_edge_features.insert(
            graph.track_edge_features.end(),
            {static_cast<float>((box.center - detection_box.center).norm()),
             static_cast<float>((sizeOf(box) - sizeOf(detection_box)).norm()),
             static_cast<float>(std::abs(wrapAngle(box.yaw - detection_box.yaw)))});
      }
    }
  }
}

}  // namespace ogr3mot

template class pcl::KdTreeFLANN<pcl::PointXYZ, flann::L2<float>>;
