#include "ogr3mot/track_updater.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ogr3mot {

namespace {
constexpr double kTimeEpsilon = 1e-6;

// Index of the first node of every frame slot: nodes are ordered by slot, then detection index.
std::vector<std::int64_t> slotStarts(const TrackingGraph& graph) {
  std::vector<std::int64_t> starts(static_cast<std::size_t>(graph.num_frames) + 1, 0);
  for (const std::int64_t slot : graph.detection_frame)
    ++starts[static_cast<std::size_t>(slot) + 1];
  std::partial_sum(starts.begin(), starts.end(), starts.begin());
  return starts;
}
}  // namespace

TrackUpdater::TrackUpdater(TrackUpdaterConfig config)
    : config_(std::move(config)), bank_(config_.kalman), rng_(config_.seed) {}

void TrackUpdater::setThresholds(float node_threshold, float edge_threshold,
                                 double max_time_since_update) {
  config_.node_threshold = node_threshold;
  config_.edge_threshold = edge_threshold;
  config_.max_time_since_update = max_time_since_update;
}

void TrackUpdater::reset() {
  bank_.clear();
  records_.clear();
  preliminary_.clear();
  preliminary_ids_.clear();
  preliminary_probability_.clear();
  assignments_.clear();
  // next_id_ goes on: ids are unique over the updater's life, so a consumer keyed by track id
  // never mixes an object from before a reset with one after it.
  rng_.seed(config_.seed);
}

void TrackUpdater::predict(double dt) {
  bank_.predictAll(dt);
  for (std::size_t i = 0; i < records_.size(); ++i) {
    records_[i].predicted = boxOf(bank_.state(i).mean);
  }
}

void TrackUpdater::apply(const TrackingGraph& graph, const GraphScores& scores,
                         const FrameWindow& window) {
  if (graph.track_ids.size() != records_.size()) {
    throw std::logic_error("TrackUpdater::apply: graph was not built from the current tracks");
  }
  if (scores.detection.size() != graph.numDetections() ||
      scores.detection_edge.size() != graph.numDetectionEdges() ||
      scores.track_edge.size() != graph.numTrackEdges()) {
    throw std::logic_error("TrackUpdater::apply: scores do not match the graph");
  }
  last_terminated_ = 0;
  last_initialised_ = 0;
  last_refused_births_ = 0;
  if (window.empty()) return;
  assignDetections(graph, scores, window);
  initialiseTracks(graph, scores, window);
  terminateTracks(window.newest().timestamp);
  recordPosteriors(window);
}

void TrackUpdater::assignDetections(const TrackingGraph& graph, const GraphScores& scores,
                                    const FrameWindow& window) {
  const double now = window.newest().timestamp;
  const auto newest_slot = static_cast<std::int64_t>(graph.num_frames - 1);
  used_.assign(graph.numDetections(), false);
  active_edges_.assign(graph.numDetections(), graph.detection_edge_source,
                       graph.detection_edge_target, scores.detection_edge, config_.edge_threshold);

  // Active track edges, most probable first within a track.
  track_edges_.clear();
  for (std::size_t e = 0; e < graph.numTrackEdges(); ++e) {
    if (scores.track_edge[e] < config_.edge_threshold) continue;
    track_edges_.push_back({graph.track_node_track[graph.track_edge_track_node[e]],
                            scores.track_edge[e], graph.track_edge_detection[e]});
  }
  std::sort(track_edges_.begin(), track_edges_.end(),
            [](const ActiveTrackEdge& a, const ActiveTrackEdge& b) {
              return a.track != b.track ? a.track < b.track : a.probability > b.probability;
            });

  // Algorithm 1, line 2: older tracks first (they are more likely true positives).
  track_order_.resize(records_.size());
  std::iota(track_order_.begin(), track_order_.end(), 0);
  std::stable_sort(track_order_.begin(), track_order_.end(), [&](std::size_t a, std::size_t b) {
    return records_[a].birth_time != records_[b].birth_time
               ? records_[a].birth_time < records_[b].birth_time
               : records_[a].id < records_[b].id;
  });

  assignments_.clear();
  if (config_.matching == Matching::kDetectionEdges) {
    assignByDetectionEdges(graph, scores, window, track_order_);
    return;
  }
  for (const std::size_t t : track_order_) {
    candidates_.clear();
    candidates_per_slot_.assign(static_cast<std::size_t>(graph.num_frames), 0);
    const auto first = std::lower_bound(
        track_edges_.begin(), track_edges_.end(), static_cast<std::int64_t>(t),
        [](const ActiveTrackEdge& edge, std::int64_t track) { return edge.track < track; });
    for (auto edge = first;
         edge != track_edges_.end() && edge->track == static_cast<std::int64_t>(t); ++edge) {
      const auto node = static_cast<std::size_t>(edge->node);
      const auto slot = static_cast<std::size_t>(graph.detection_frame[node]);
      if (used_[node] || candidates_per_slot_[slot] >= config_.max_candidates_per_frame) continue;
      ++candidates_per_slot_[slot];
      candidates_.push_back({edge->node, graph.detection_frame[node], graph.detection_score[node]});
    }
    TrackAssignment assignment{records_[t].id, {}, 0, false};
    if (config_.matching == Matching::kNaive) {
      // Candidates are in descending track-edge probability: the first newest-frame one wins.
      const auto newest =
          std::find_if(candidates_.begin(), candidates_.end(),
                       [&](const AssignmentCandidate& c) { return c.frame_slot == newest_slot; });
      if (newest != candidates_.end()) assignment.nodes = {newest->node};
    } else {
      const AssignmentChoice& choice = search_.select(candidates_, active_edges_, rng_);
      assignment.nodes = choice.nodes;
      assignment.quality = choice.quality;
    }
    for (const std::int64_t node : assignment.nodes) {
      used_[static_cast<std::size_t>(node)] = true;  // Algorithm 1, line 23
      if (graph.detection_frame[static_cast<std::size_t>(node)] != newest_slot) continue;
      const DetectionRef& ref = graph.detection_refs[static_cast<std::size_t>(node)];
      updateTrack(t, window.detection(ref.frame_sequence, ref.index),
                  scores.detection[static_cast<std::size_t>(node)], ref, now);
      assignment.updated = true;
    }
    assignments_.push_back(std::move(assignment));
  }
}

void TrackUpdater::updateTrack(std::size_t track, const Detection& detection,
                               float classifier_score, const DetectionRef& ref, double now) {
  bank_.update(track, detection);
  TrackRecord& record = records_[track];
  ++record.hits;
  record.tentative = false;
  record.last_update_time = now;
  record.detection_score_sum += detection.score;
  record.classifier_score_sum += classifier_score;
  record.addGtVote(detection.gt_instance_id.value_or(-1));
  record.matched.push_back(ref);
}

void TrackUpdater::assignByDetectionEdges(const TrackingGraph& graph, const GraphScores& scores,
                                          const FrameWindow& window,
                                          const std::vector<std::size_t>& order) {
  const double now = window.newest().timestamp;
  const std::vector<std::int64_t> starts = slotStarts(graph);
  const auto newest_slot = static_cast<std::size_t>(graph.num_frames - 1);
  // Node of a detection of the window: nodes are ordered by frame slot, then detection index.
  const auto node_of = [&](const DetectionRef& ref) -> std::int64_t {
    for (std::size_t slot = 0; slot < window.size(); ++slot) {
      if (window.at(slot).sequence == ref.frame_sequence) return starts[slot] + ref.index;
    }
    return -1;
  };
  // Active detection edges into the newest frame, by source: a track looks up only its own.
  newest_partners_.clear();
  for (std::size_t e = 0; e < graph.numDetectionEdges(); ++e) {
    const std::int64_t target = graph.detection_edge_target[e];
    if (scores.detection_edge[e] < config_.edge_threshold || target < starts[newest_slot]) continue;
    newest_partners_.emplace_back(graph.detection_edge_source[e], target);
  }
  std::sort(newest_partners_.begin(), newest_partners_.end());
  for (const std::size_t t : order) {
    std::vector<std::pair<std::int64_t, int>>& votes = mpn_votes_;
    votes.clear();
    for (const DetectionRef& ref : records_[t].matched) {
      const std::int64_t earlier = node_of(ref);
      if (earlier < 0) continue;
      const auto first = std::lower_bound(newest_partners_.begin(), newest_partners_.end(),
                                          std::make_pair(earlier, std::int64_t{-1}));
      for (auto edge = first; edge != newest_partners_.end() && edge->first == earlier; ++edge) {
        const auto vote = std::find_if(votes.begin(), votes.end(),
                                       [&](const auto& v) { return v.first == edge->second; });
        if (vote == votes.end()) {
          votes.emplace_back(edge->second, 1);
        } else {
          ++vote->second;
        }
      }
    }
    // The active newest detection joined to most of the track's detections; then the highest
    // score, then the first node.
    std::int64_t best = -1;
    int best_quality = 0;
    for (const auto& [node, quality] : votes) {
      const auto n = static_cast<std::size_t>(node);
      if (used_[n] || !activeDetection(graph, scores, window, n)) continue;
      const bool tie = best >= 0 && quality == best_quality;
      const double score = graph.detection_score[n];
      if (quality > best_quality ||
          (tie && (score > graph.detection_score[best] ||
                   (score == graph.detection_score[best] && node < best)))) {
        best = node;
        best_quality = quality;
      }
    }
    TrackAssignment assignment{records_[t].id, {}, best_quality, false};
    if (best >= 0) {
      used_[static_cast<std::size_t>(best)] = true;
      const DetectionRef& ref = graph.detection_refs[static_cast<std::size_t>(best)];
      updateTrack(t, window.detection(ref.frame_sequence, ref.index),
                  scores.detection[static_cast<std::size_t>(best)], ref, now);
      assignment.nodes = {best};
      assignment.updated = true;
    }
    assignments_.push_back(std::move(assignment));
  }
}

void TrackUpdater::initialiseTracks(const TrackingGraph& graph, const GraphScores& scores,
                                    const FrameWindow& window) {
  const double now = window.newest().timestamp;
  const std::int64_t newest_slot = graph.num_frames - 1;
  const std::vector<std::int64_t> starts = slotStarts(graph);
  const auto is_free_active_newest = [&](std::int64_t node) {
    const auto n = static_cast<std::size_t>(node);
    return graph.detection_frame[n] == newest_slot && !used_[n] &&
           activeDetection(graph, scores, window, n);
  };

  // Step two of Sec. 3.2 "Initialization": last step's preliminary detections, now in the second
  // newest frame, become tracks when an active detection edge joins them to a free active
  // detection of the newest frame.
  if (graph.num_frames >= 2) {
    const std::int64_t previous_slot = newest_slot - 1;
    const std::int64_t previous_sequence =
        window.at(static_cast<std::size_t>(previous_slot)).sequence;
    std::vector<std::int64_t> preliminary_nodes;
    // With output_preliminary: the id each preliminary node reserved (scratch, reused).
    if (!preliminary_ids_.empty()) reserved_id_.assign(graph.numDetections(), 0);
    for (std::size_t p = 0; p < preliminary_.size(); ++p) {
      const DetectionRef& ref = preliminary_[p];
      if (ref.frame_sequence != previous_sequence) continue;
      const std::int64_t node = starts[static_cast<std::size_t>(previous_slot)] + ref.index;
      if (used_[static_cast<std::size_t>(node)]) continue;
      preliminary_nodes.push_back(node);
      if (!preliminary_ids_.empty())
        reserved_id_[static_cast<std::size_t>(node)] = preliminary_ids_[p];
    }
    // Stronger preliminaries choose first; each newest detection confirms at most one.
    std::stable_sort(preliminary_nodes.begin(), preliminary_nodes.end(),
                     [&](std::int64_t a, std::int64_t b) {
                       return graph.detection_score[a] > graph.detection_score[b];
                     });
    std::vector<std::int64_t> rank(graph.numDetections(), -1);
    for (std::size_t r = 0; r < preliminary_nodes.size(); ++r) {
      rank[static_cast<std::size_t>(preliminary_nodes[r])] = static_cast<std::int64_t>(r);
    }
    std::vector<std::vector<std::int64_t>> partners(preliminary_nodes.size());
    for (std::size_t e = 0; e < graph.numDetectionEdges(); ++e) {
      if (scores.detection_edge[e] < config_.edge_threshold) continue;
      const std::int64_t a = graph.detection_edge_source[e];
      const std::int64_t b = graph.detection_edge_target[e];
      if (rank[a] >= 0 && graph.detection_frame[b] == newest_slot) partners[rank[a]].push_back(b);
    }
    const WindowFrame& previous_frame = window.at(static_cast<std::size_t>(previous_slot));
    for (std::size_t r = 0; r < preliminary_nodes.size(); ++r) {
      std::int64_t best = -1;
      for (const std::int64_t partner : partners[r]) {
        if (!is_free_active_newest(partner)) continue;
        if (best < 0 || graph.detection_score[partner] > graph.detection_score[best])
          best = partner;
      }
      if (best < 0) continue;
      used_[static_cast<std::size_t>(best)] = true;
      used_[static_cast<std::size_t>(preliminary_nodes[r])] = true;
      const DetectionRef& earlier = graph.detection_refs[preliminary_nodes[r]];
      const DetectionRef& newest = graph.detection_refs[best];
      const auto earlier_node = static_cast<std::size_t>(preliminary_nodes[r]);
      addTrack(window, newest, &earlier,
               scores.detection[static_cast<std::size_t>(best)] + scores.detection[earlier_node],
               previous_frame.timestamp, now,
               preliminary_ids_.empty() ? 0 : reserved_id_[earlier_node]);
    }
  }

  // Step one: free active detections of the newest frame become preliminary tracks, or (our
  // option, birth_threshold < 1) a track at once when their probability is above the threshold.
  preliminary_.clear();
  preliminary_ids_.clear();
  preliminary_probability_.clear();
  for (std::int64_t node = starts[newest_slot]; node < starts[newest_slot + 1]; ++node) {
    if (!is_free_active_newest(node)) continue;
    const auto n = static_cast<std::size_t>(node);
    const DetectionRef& ref = graph.detection_refs[n];
    const ObjectClass object_class = window.detection(ref.frame_sequence, ref.index).object_class;
    const float birth_threshold =
        config_.class_birth_threshold[classIndex(object_class)].value_or(config_.birth_threshold);
    if (scores.detection[n] > birth_threshold) {
      used_[n] = true;
      addTrack(window, ref, nullptr, scores.detection[n], now, now);
      continue;
    }
    preliminary_.push_back(ref);
    if (config_.output_preliminary) {
      used_[n] = true;  // reported under its future id: claimed (unclaimedNewest)
      preliminary_ids_.push_back(next_id_++);
      preliminary_probability_.push_back(scores.detection[n]);
    }
  }
}

void TrackUpdater::unclaimedNewest(const TrackingGraph& graph,
                                   std::vector<std::size_t>& nodes) const {
  nodes.clear();
  if (used_.size() != graph.numDetections()) return;  // no step on this graph
  const std::int64_t newest_slot = graph.num_frames - 1;
  for (std::size_t n = 0; n < graph.numDetections(); ++n) {
    if (graph.detection_frame[n] == newest_slot && !used_[n]) nodes.push_back(n);
  }
}

bool TrackUpdater::activeDetection(const TrackingGraph& graph, const GraphScores& scores,
                                   const FrameWindow& window, std::size_t n) const {
  const DetectionRef& ref = graph.detection_refs[n];
  const ObjectClass object_class = window.detection(ref.frame_sequence, ref.index).object_class;
  return scores.detection[n] >=
         config_.class_node_threshold[classIndex(object_class)].value_or(config_.node_threshold);
}

void TrackUpdater::reservePreliminaryId(std::size_t p, std::uint32_t id) {
  if (preliminary_ids_.size() != preliminary_.size())
    preliminary_ids_.assign(preliminary_.size(), 0);
  preliminary_ids_.at(p) = id;
}

void TrackUpdater::appendPreliminary(const FrameWindow& window, std::vector<Track>& out) const {
  if (!config_.output_preliminary) return;  // preliminary_ids_ may hold residual ids
  for (std::size_t p = 0; p < preliminary_ids_.size(); ++p) {
    const Detection& detection =
        window.detection(preliminary_[p].frame_sequence, preliminary_[p].index);
    Track track;
    track.id = preliminary_ids_[p];
    track.box = detection.box;
    if (detection.has_velocity) track.velocity.head<2>() = detection.velocity;
    track.object_class = detection.object_class;
    track.hits = 1;
    track.tracking_score =
        combineTrackScore(config_.track_score, detection.score, preliminary_probability_[p]);
    track.confirmed = false;
    out.push_back(track);
  }
}

double combineTrackScore(TrackScore kind, double detection_mean, double classifier_mean) {
  if (kind == TrackScore::kClassifier) return classifier_mean;
  if (kind == TrackScore::kGeometric) {
    return std::sqrt(std::max(0.0, detection_mean) * classifier_mean);
  }
  return detection_mean;
}

void TrackUpdater::addTrack(const FrameWindow& window, const DetectionRef& newest_ref,
                            const DetectionRef* earlier_ref, float classifier_score_sum,
                            double earlier_time, double now, std::uint32_t id) {
  if (records_.size() >= config_.max_tracks) {
    ++last_refused_births_;
    return;
  }
  const Detection& newest = window.detection(newest_ref.frame_sequence, newest_ref.index);
  const Detection* earlier =
      earlier_ref ? &window.detection(earlier_ref->frame_sequence, earlier_ref->index) : nullptr;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // a single-detection birth without velocity
  if (newest.has_velocity && config_.kalman.measure_velocity) {
    velocity.head<2>() = newest.velocity;
  } else if (earlier && now > earlier_time) {
    velocity.head<2>() = (newest.box.center - earlier->box.center).head<2>() / (now - earlier_time);
  }
  bank_.add(newest, velocity);
  TrackRecord record;
  record.id = id != 0 ? id : next_id_++;
  record.object_class = newest.object_class;
  record.birth_time = earlier_time;
  record.last_update_time = now;
  record.hits = earlier ? 2 : 1;
  record.tentative = !earlier && classifier_score_sum < config_.confirm_threshold;
  record.detection_score_sum = (earlier ? earlier->score : 0.0) + newest.score;
  record.classifier_score_sum = classifier_score_sum;
  record.matched = {newest_ref};
  if (earlier) {
    record.history.push_back({earlier_ref->frame_sequence, earlier->box});
    record.matched.insert(record.matched.begin(), *earlier_ref);
    record.addGtVote(earlier->gt_instance_id.value_or(-1));
  }
  record.predicted = newest.box;
  record.addGtVote(newest.gt_instance_id.value_or(-1));
  records_.push_back(std::move(record));
  ++last_initialised_;
}

void TrackUpdater::terminateTracks(double now) {
  for (std::size_t i = records_.size(); i-- > 0;) {
    if (now - records_[i].last_update_time < config_.max_time_since_update - kTimeEpsilon) continue;
    bank_.erase(i);
    records_[i] = std::move(records_.back());
    records_.pop_back();
    ++last_terminated_;
  }
}

void TrackUpdater::recordPosteriors(const FrameWindow& window) {
  const std::int64_t sequence = window.newest().sequence;
  // The next graph holds this frame and the T-2 before it as past frames.
  const std::size_t keep = window.capacity() > 1 ? window.capacity() - 1 : 0;
  for (std::size_t i = 0; i < records_.size(); ++i) {
    std::vector<BoxAtFrame>& history = records_[i].history;
    history.push_back({sequence, boxOf(bank_.state(i).mean)});
    if (history.size() > keep) history.erase(history.begin(), history.end() - keep);
    std::vector<DetectionRef>& matched = records_[i].matched;
    matched.erase(std::remove_if(matched.begin(), matched.end(),
                                 [&](const DetectionRef& ref) {
                                   return ref.frame_sequence + static_cast<std::int64_t>(keep) <=
                                          sequence;
                                 }),
                  matched.end());
  }
}

Track TrackUpdater::snapshot(std::size_t index, double now) const {
  const TrackRecord& record = records_.at(index);
  const KalmanState& state = bank_.state(index);
  Track track;
  track.id = record.id;
  track.box = boxOf(state.mean);
  track.velocity = state.mean.segment<3>(kVx);
  track.object_class = record.object_class;
  track.age = now - record.birth_time;
  track.time_since_update = now - record.last_update_time;
  track.hits = record.hits;
  const double hits = std::max<double>(1.0, record.hits);
  const double detection_mean = record.detection_score_sum / hits;
  const double classifier_mean = record.classifier_score_sum / hits;
  track.tracking_score =
      combineTrackScore(config_.track_score, detection_mean, classifier_mean) *
      std::max(0.0, 1.0 - track.time_since_update / config_.max_time_since_update);
  track.position_covariance = state.covariance.block<3, 3>(kX, kX);
  track.velocity_covariance = state.covariance.block<3, 3>(kVx, kVx);
  return track;
}

}  // namespace ogr3mot
