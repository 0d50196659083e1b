#include "ogr3mot/training_graphs.h"

#include <limits>

#include "ogr3mot/oracle_classifier.h"
#include "ogr3mot/tracker.h"

namespace ogr3mot {

namespace {

// Wraps the driving classifier and keeps every graph with its oracle labels.
class RecordingClassifier : public Classifier {
 public:
  RecordingClassifier(Classifier* driver, std::vector<LabelledGraph>& out)
      : driver_(driver), out_(out) {}
  using Classifier::classify;
  void classify(const TrackingGraph& graph, GraphScores& scores) override {
    LabelledGraph sample;
    sample.graph = graph;
    oracle_.classify(graph, sample.labels);
    out_.push_back(std::move(sample));
    if (driver_ != nullptr) {
      driver_->classify(graph, scores);
    } else {
      scores = out_.back().labels;
    }
  }

 private:
  Classifier* driver_;
  OracleClassifier oracle_;
  std::vector<LabelledGraph>& out_;
};

class SilentSink : public LogSink {
 public:
  void log(LogLevel, const std::string&) override {}
};

template <typename T>
void keepRows(std::vector<T>& values, const std::vector<bool>& keep, std::size_t width) {
  std::size_t out = 0;
  for (std::size_t row = 0; row < keep.size(); ++row) {
    if (!keep[row]) continue;
    for (std::size_t k = 0; k < width; ++k) values[out * width + k] = values[row * width + k];
    ++out;
  }
  values.resize(out * width);
}

}  // namespace

TrainingGraphGenerator::TrainingGraphGenerator(PipelineConfig config,
                                               AugmentationConfig augmentation)
    : config_(std::move(config)), augmentation_(augmentation), rng_(augmentation.seed) {}

Frame TrainingGraphGenerator::augmentedFrame(const SequenceFrame& frame,
                                             const std::vector<double>& end_time) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, augmentation_.position_noise);
  Frame out;
  out.timestamp = frame.frame.timestamp;
  out.ego_pose = frame.frame.ego_pose;
  for (const Detection& detection : frame.frame.detections) {
    if (detection.gt_instance_id &&
        frame.frame.timestamp >= end_time[static_cast<std::size_t>(*detection.gt_instance_id)]) {
      continue;
    }
    if (augmentation_.drop_detection > 0.0 && unit(rng_) < augmentation_.drop_detection) continue;
    Detection copy = detection;
    if (augmentation_.position_noise > 0.0) {
      copy.box.center.x() += noise(rng_);
      copy.box.center.y() += noise(rng_);
    }
    out.detections.push_back(copy);
  }
  return out;
}

void TrainingGraphGenerator::dropTracks(LabelledGraph& sample) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Drawn only when enabled, so configs without it keep their random sequence (and graphs).
  const bool drop_all =
      augmentation_.drop_all_tracks > 0.0 && unit(rng_) < augmentation_.drop_all_tracks;
  if (augmentation_.drop_track <= 0.0 && !drop_all) return;
  for (std::size_t track = sample.graph.track_ids.size(); track-- > 0;) {
    if (drop_all || unit(rng_) < augmentation_.drop_track) removeTrack(sample, track);
  }
}

std::vector<LabelledGraph> TrainingGraphGenerator::generate(const Sequence& sequence,
                                                            Classifier* driver) {
  // Termination augmentation: some objects stop being detected at a random time.
  std::vector<double> end_time(sequence.instances.size(), std::numeric_limits<double>::infinity());
  if (augmentation_.end_object > 0.0 && !sequence.frames.empty()) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double first = sequence.frames.front().frame.timestamp;
    const double last = sequence.frames.back().frame.timestamp;
    for (double& end : end_time) {
      if (unit(rng_) < augmentation_.end_object) end = first + unit(rng_) * (last - first);
    }
  }
  std::vector<LabelledGraph> graphs;
  SilentSink sink;
  Tracker tracker(config_.tracker, std::make_unique<RecordingClassifier>(driver, graphs), sink);
  for (const SequenceFrame& frame : sequence.frames) tracker.step(augmentedFrame(frame, end_time));
  for (LabelledGraph& sample : graphs) dropTracks(sample);
  return graphs;
}

void removeTrack(LabelledGraph& sample, std::size_t track) {
  TrackingGraph& g = sample.graph;
  const auto removed = static_cast<std::int64_t>(track);
  // Track nodes of this track go; later tracks move down by one.
  std::vector<bool> keep_node(g.numTrackNodes());
  std::vector<std::int64_t> new_node(g.numTrackNodes(), -1);
  std::int64_t next = 0;
  for (std::size_t k = 0; k < g.numTrackNodes(); ++k) {
    keep_node[k] = g.track_node_track[k] != removed;
    if (keep_node[k]) new_node[k] = next++;
  }
  std::vector<bool> keep_edge(g.numTrackEdges());
  for (std::size_t e = 0; e < g.numTrackEdges(); ++e) {
    keep_edge[e] = keep_node[static_cast<std::size_t>(g.track_edge_track_node[e])];
  }
  keepRows(g.track_features, keep_node, kTrackFeatureDim);
  keepRows(g.track_node_frame, keep_node, 1);
  keepRows(g.track_node_track, keep_node, 1);
  for (std::int64_t& t : g.track_node_track) t -= t > removed ? 1 : 0;
  keepRows(g.track_edge_features, keep_edge, kTrackEdgeFeatureDim);
  keepRows(g.track_edge_detection, keep_edge, 1);
  keepRows(g.track_edge_track_node, keep_edge, 1);
  for (std::int64_t& k : g.track_edge_track_node) k = new_node[static_cast<std::size_t>(k)];
  keepRows(sample.labels.track_edge, keep_edge, 1);
  g.track_ids.erase(g.track_ids.begin() + removed);
  g.track_gt.erase(g.track_gt.begin() + removed);
}

}  // namespace ogr3mot
