#include "ogr3mot/graph_builder.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "frame_index.h"

namespace ogr3mot {

namespace {

Eigen::Vector3d sizeOf(const Box3D& box) {
  return {box.width, box.length, box.height};
}

void writePosition(const Eigen::Vector3d& position, const Eigen::Vector3d& center, float* f) {
  for (int k = 0; k < 3; ++k) f[k] = static_cast<float>(position(k) - center(k));
}

// Detection edge features of Sec. 3.1 (layout in tracking_graph.h), from a to the later b.
void appendDetectionEdgeFeatures(const Detection& a, const Detection& b, double dt,
                                 bool use_velocity, std::vector<float>& features) {
  const Eigen::Vector3d dp = b.box.center - a.box.center;
  const Eigen::Vector2d va = use_velocity && a.has_velocity ? a.velocity : Eigen::Vector2d::Zero();
  const Eigen::Vector2d vb = use_velocity && b.has_velocity ? b.velocity : Eigen::Vector2d::Zero();
  const Eigen::Vector3d ds = sizeOf(b.box) - sizeOf(a.box);
  const Eigen::Vector2d forward = dp.head<2>() - va * dt;
  const Eigen::Vector2d backward = -dp.head<2>() + vb * dt;
  features.insert(
      features.end(),
      {static_cast<float>(dt), static_cast<float>(dp.x()), static_cast<float>(dp.y()),
       static_cast<float>(dp.z()), static_cast<float>(ds.x()), static_cast<float>(ds.y()),
       static_cast<float>(ds.z()), static_cast<float>(forward.x()), static_cast<float>(forward.y()),
       static_cast<float>(backward.x()), static_cast<float>(backward.y())});
}

// No index subset: every point of a query cloud is searched.
const pcl::Indices kAllPoints;

}  // namespace

// The builder's state: the per-frame indices (KD-trees) and the buffers reused frame to frame.
class GraphBuilder::Impl {
 public:
  explicit Impl(const GraphBuilderConfig& config) : config_(config) {}

  void build(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
             TrackingGraph& graph);
  double detectionEdgeGate(ObjectClass object_class, double dt) const;
  const GraphBuilderConfig& config() const { return config_; }
  std::uint64_t droppedEdges() const { return dropped_edges_; }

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
  void keepNearest(Neighbours& neighbours,
                   const std::vector<std::vector<float>>& squared_distances);

  GraphBuilderConfig config_;
  // One per frame of the window and spare ones to reuse; a deque so references stay valid.
  std::deque<FrameIndex> frame_indices_;
  std::vector<FrameIndex*> slot_index_;        // the index of each window slot
  std::vector<std::int64_t> slot_first_node_;  // the first detection node of each slot
  std::vector<const Detection*> node_detection_;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  std::vector<Box3D> track_node_box_;
  std::vector<ObjectClass> track_node_class_;
  std::vector<std::size_t> track_node_row_;   // the node's point in its TrackNodeGroup
  std::vector<TrackNodeGroup> track_groups_;  // [slot][class], flattened
  Neighbours neighbours_;
  std::vector<std::vector<float>> squared_distances_;
  std::vector<std::size_t> nearest_;  // scratch of keepNearest
  std::uint64_t dropped_edges_ = 0;
};

GraphBuilder::GraphBuilder(GraphBuilderConfig config) : impl_(std::make_unique<Impl>(config)) {}
GraphBuilder::~GraphBuilder() = default;
GraphBuilder::GraphBuilder(GraphBuilder&&) noexcept = default;
GraphBuilder& GraphBuilder::operator=(GraphBuilder&&) noexcept = default;

void GraphBuilder::build(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
                         TrackingGraph& graph) {
  impl_->build(window, tracks, graph);
}
const GraphBuilderConfig& GraphBuilder::config() const {
  return impl_->config();
}
std::uint64_t GraphBuilder::droppedEdges() const {
  return impl_->droppedEdges();
}
double GraphBuilder::detectionEdgeGate(ObjectClass object_class, double dt) const {
  return impl_->detectionEdgeGate(object_class, dt);
}

double GraphBuilder::Impl::detectionEdgeGate(ObjectClass object_class, double dt) const {
  const ClassGate& gate = config_.gates[classIndex(object_class)];
  return gate.max_speed * std::abs(dt) + gate.detection_margin;
}

void GraphBuilder::Impl::build(const FrameWindow& window, const std::vector<TrackRecord>& tracks,
                               TrackingGraph& graph) {
  graph.clear();
  graph.num_frames = static_cast<int>(window.size());
  indexWindow(window);
  addDetectionNodes(window, graph);
  addTrackNodes(window, tracks, graph);
  addDetectionEdges(window, graph);
  searchTrackEdges(window.size());
  addTrackEdges(graph);
}

void GraphBuilder::Impl::indexWindow(const FrameWindow& window) {
  slot_index_.clear();
  for (std::size_t slot = 0; slot < window.size(); ++slot) {
    slot_index_.push_back(&indexOf(window.at(slot), window));
  }
}

FrameIndex& GraphBuilder::Impl::indexOf(const WindowFrame& frame, const FrameWindow& window) {
  for (FrameIndex& index : frame_indices_) {
    if (index.uid() == frame.uid) return index;
  }
  // Reuse the index of a frame that has left the window, or add one.
  const auto in_window = [&window](std::uint64_t uid) {
    for (std::size_t slot = 0; slot < window.size(); ++slot) {
      if (window.at(slot).uid == uid) return true;
    }
    return false;
  };
  auto spare = std::find_if(frame_indices_.begin(), frame_indices_.end(),
                            [&](const FrameIndex& index) { return !in_window(index.uid()); });
  FrameIndex& index = spare != frame_indices_.end() ? *spare : frame_indices_.emplace_back();
  index.reset(frame, config_.use_velocity);
  return index;
}

void GraphBuilder::Impl::addDetectionNodes(const FrameWindow& window, TrackingGraph& graph) {
  node_detection_.clear();
  slot_first_node_.clear();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t slot = 0; slot < window.size(); ++slot) {
    const WindowFrame& frame = window.at(slot);
    slot_first_node_.push_back(static_cast<std::int64_t>(node_detection_.size()));
    for (std::size_t i = 0; i < frame.detections.size(); ++i) {
      const Detection& detection = frame.detections[i];
      node_detection_.push_back(&detection);
      sum += detection.box.center;
      graph.detection_frame.push_back(static_cast<std::int64_t>(slot));
      graph.detection_refs.push_back({frame.sequence, static_cast<std::int32_t>(i)});
      graph.detection_score.push_back(detection.score);
      graph.detection_gt.push_back(detection.gt_instance_id.value_or(-1));
    }
    const std::vector<float>& rows = slot_index_[slot]->nodeFeatures();
    graph.detection_features.insert(graph.detection_features.end(), rows.begin(), rows.end());
  }
  // Sec. 3.1: positions are given in a frame centred at the mean of all detections in the graph.
  center_ = node_detection_.empty() ? Eigen::Vector3d::Zero()
                                    : Eigen::Vector3d(sum / node_detection_.size());
  for (std::size_t node = 0; node < node_detection_.size(); ++node) {
    writePosition(node_detection_[node]->box.center, center_,
                  graph.detection_features.data() + node * kDetectionFeatureDim);
  }
}

void GraphBuilder::Impl::addTrackNodes(const FrameWindow& window,
                                       const std::vector<TrackRecord>& tracks,
                                       TrackingGraph& graph) {
  track_node_box_.clear();
  track_node_class_.clear();
  track_node_row_.clear();
  if (track_groups_.size() < window.size() * kNumObjectClasses) {
    track_groups_.resize(window.size() * kNumObjectClasses);
  }
  for (TrackNodeGroup& group : track_groups_) group.points.clear();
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
      pcl::PointCloud<pcl::PointXYZ>& group = groupOf(classIndex(track.object_class), slot).points;
      track_node_row_.push_back(group.size());
      group.push_back(FrameIndex::bevPoint(box->center));
      std::vector<float>& f = graph.track_features;
      f.resize(f.size() + 3);
      writePosition(box->center, center_, f.data() + f.size() - 3);
      f.insert(f.end(), {static_cast<float>(box->width), static_cast<float>(box->length),
                         static_cast<float>(box->height), static_cast<float>(std::sin(box->yaw)),
                         static_cast<float>(std::cos(box->yaw))});
      f.resize(f.size() + kNumObjectClasses);
      writeOneHot(track.object_class, f.data() + f.size() - kNumObjectClasses);
    }
  }
}

// Edges between every pair of slots, the newer slot outer: all but the pairs with the newest
// frame were searched when an earlier graph was built.
void GraphBuilder::Impl::addDetectionEdges(const FrameWindow& window, TrackingGraph& graph) {
  for (std::size_t later = 1; later < window.size(); ++later) {
    for (std::size_t earlier = 0; earlier < later; ++earlier) {
      const FrameIndex::EdgesFrom& edges = edgesBetween(window, earlier, later);
      for (std::size_t e = 0; e < edges.earlier.size(); ++e) {
        graph.detection_edge_source.push_back(slot_first_node_[earlier] + edges.earlier[e]);
        graph.detection_edge_target.push_back(slot_first_node_[later] + edges.later[e]);
      }
      graph.detection_edge_features.insert(graph.detection_edge_features.end(),
                                           edges.features.begin(), edges.features.end());
    }
  }
}

const FrameIndex::EdgesFrom& GraphBuilder::Impl::edgesBetween(const FrameWindow& window,
                                                              std::size_t earlier,
                                                              std::size_t later) {
  const WindowFrame& earlier_frame = window.at(earlier);
  FrameIndex& later_index = *slot_index_[later];
  if (const FrameIndex::EdgesFrom* edges = later_index.edgesFrom(earlier_frame.uid)) return *edges;
  searchDetectionEdges(earlier_frame, *slot_index_[earlier], window.at(later), later_index);
  return *later_index.edgesFrom(earlier_frame.uid);
}

// Sec. 3.1 truncation: detections of the same class dt apart are joined only within
// max_speed * dt + detection_margin. One batched search per class: the earlier frame's
// detections against the later frame's tree.
void GraphBuilder::Impl::searchDetectionEdges(const WindowFrame& earlier,
                                              const FrameIndex& earlier_index,
                                              const WindowFrame& later, FrameIndex& later_index) {
  FrameIndex::EdgesFrom& edges = later_index.startEdgesFrom(earlier.uid);
  const double dt = later.timestamp - earlier.timestamp;
  for (std::size_t c = 0; c < kNumObjectClasses; ++c) {
    const FrameIndex::ClassPoints& sources = earlier_index.points(c);
    const FrameIndex::ClassPoints& targets = later_index.points(c);
    if (sources.cloud->empty() || targets.cloud->empty()) continue;
    const double gate = detectionEdgeGate(static_cast<ObjectClass>(c), dt);
    // Slack for float rounding in the tree; the exact gate is checked below in double.
    targets.tree.radiusSearch(*sources.cloud, kAllPoints, gate + 1e-3, neighbours_,
                              squared_distances_);
    keepNearest(neighbours_, squared_distances_);
    for (std::size_t point = 0; point < sources.cloud->size(); ++point) {
      const std::int32_t i = sources.detection[point];
      const Detection& a = earlier.detections[static_cast<std::size_t>(i)];
      for (const int neighbour : neighbours_[point]) {
        const std::int32_t j = targets.detection[static_cast<std::size_t>(neighbour)];
        const Detection& b = later.detections[static_cast<std::size_t>(j)];
        if ((b.box.center - a.box.center).head<2>().norm() > gate) continue;
        edges.earlier.push_back(i);
        edges.later.push_back(j);
        appendDetectionEdgeFeatures(a, b, dt, config_.use_velocity, edges.features);
      }
    }
  }
}

void GraphBuilder::Impl::keepNearest(Neighbours& neighbours,
                                     const std::vector<std::vector<float>>& squared_distances) {
  for (std::size_t point = 0; point < neighbours.size(); ++point) {
    auto& found = neighbours[point];
    if (found.size() <= config_.max_edges_per_node) continue;  // the common case: untouched
    const std::vector<float>& distance = squared_distances[point];
    nearest_.resize(found.size());
    for (std::size_t k = 0; k < nearest_.size(); ++k) nearest_[k] = k;
    const auto cut = nearest_.begin() + static_cast<std::ptrdiff_t>(config_.max_edges_per_node);
    std::nth_element(nearest_.begin(), cut, nearest_.end(),
                     [&](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
    nearest_.resize(config_.max_edges_per_node);
    std::sort(nearest_.begin(), nearest_.end());  // the kept neighbours in search order
    for (std::size_t k = 0; k < nearest_.size(); ++k) found[k] = found[nearest_[k]];
    found.resize(nearest_.size());
    dropped_edges_ += distance.size() - nearest_.size();
  }
}

bool GraphBuilder::Impl::joinsTrackEdge(ObjectClass track_class,
                                        std::size_t detection_class) const {
  return !config_.track_edges_same_class_only || detection_class == classIndex(track_class);
}

void GraphBuilder::Impl::searchTrackEdges(std::size_t num_slots) {
  for (std::size_t slot = 0; slot < num_slots; ++slot) {
    for (std::size_t track_class = 0; track_class < kNumObjectClasses; ++track_class) {
      TrackNodeGroup& group = groupOf(track_class, slot);
      if (group.points.empty()) continue;
      const auto object_class = static_cast<ObjectClass>(track_class);
      const double gate = config_.gate_track_edges ? config_.gates[track_class].track_edge_gate
                                                   : std::numeric_limits<float>::max();
      for (std::size_t c = 0; c < kNumObjectClasses; ++c) {
        const FrameIndex::ClassPoints& detections = slot_index_[slot]->points(c);
        if (!joinsTrackEdge(object_class, c) || detections.cloud->empty()) continue;
        detections.tree.radiusSearch(group.points, kAllPoints, gate, group.neighbours[c],
                                     squared_distances_);
        keepNearest(group.neighbours[c], squared_distances_);
      }
    }
  }
}

// Reads the batched results track node by track node, so the edges keep the order of the nodes.
void GraphBuilder::Impl::addTrackEdges(TrackingGraph& graph) {
  for (std::size_t k = 0; k < track_node_box_.size(); ++k) {
    const Box3D& box = track_node_box_[k];
    const ObjectClass track_class = track_node_class_[k];
    const auto slot = static_cast<std::size_t>(graph.track_node_frame[k]);
    const TrackNodeGroup& group = groupOf(classIndex(track_class), slot);
    for (std::size_t c = 0; c < kNumObjectClasses; ++c) {
      const FrameIndex::ClassPoints& detections = slot_index_[slot]->points(c);
      if (!joinsTrackEdge(track_class, c) || detections.cloud->empty()) continue;
      for (const int point : group.neighbours[c][track_node_row_[k]]) {
        const std::int64_t i =
            slot_first_node_[slot] + detections.detection[static_cast<std::size_t>(point)];
        const Box3D& detection_box = node_detection_[static_cast<std::size_t>(i)]->box;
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
