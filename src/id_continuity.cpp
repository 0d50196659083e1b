#include "ogr3mot/id_continuity.h"

#include <algorithm>

namespace ogr3mot {

IdContinuity::IdContinuity(IdContinuityConfig config,
                           const std::array<ClassGate, kNumObjectClasses>& gates)
    : config_(config), gates_(gates) {}

void IdContinuity::reset() {
  reported_of_.clear();
  holder_of_.clear();
  last_box_.clear();
  last_seen_.clear();
  last_frame_time_.reset();
}

void IdContinuity::apply(double timestamp, double forget_after, std::vector<Track>& tracks) {
  settleClaims(tracks);
  handOver(timestamp, tracks);
  for (Track& track : tracks) {
    const std::uint32_t internal = track.id;
    track.id = reported_of_.at(internal);
    remember(timestamp, track);
    last_seen_[internal] = timestamp;
  }
  forget(timestamp, forget_after);
  last_frame_time_ = timestamp;
}

void IdContinuity::remember(double timestamp, const Track& track) {
  const Eigen::Vector2d position = track.box.center.head<2>();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  const auto last = last_box_.find(track.id);
  // A velocity only from boxes of consecutive frames: across a gap the box may be another
  // object's.
  if (last != last_box_.end() && last_frame_time_ && last->second.time == *last_frame_time_ &&
      timestamp > last->second.time) {
    velocity = (position - last->second.position) / (timestamp - last->second.time);
  }
  last_box_[track.id] = {track.object_class, position, velocity, timestamp};
}

void IdContinuity::revert(std::uint32_t internal) {
  // Its own id may have passed on while it was forgotten: it takes it back.
  const auto holder = holder_of_.find(internal);
  if (holder != holder_of_.end() && holder->second != internal) {
    const std::uint32_t other = holder->second;
    reported_of_[other] = other;
    holder_of_[other] = other;
  }
  reported_of_[internal] = internal;
  holder_of_[internal] = internal;
}

void IdContinuity::settleClaims(const std::vector<Track>& tracks) {
  claimant_.clear();
  for (const Track& track : tracks) {
    const auto mapped = reported_of_.find(track.id);
    if (mapped == reported_of_.end()) continue;
    const auto [claim, first] = claimant_.emplace(mapped->second, track.id);
    if (!first) claim->second = std::min(claim->second, track.id);
  }
  for (const Track& track : tracks) {
    const auto mapped = reported_of_.find(track.id);
    if (mapped != reported_of_.end() && claimant_.at(mapped->second) != track.id) {
      revert(track.id);
    }
  }
  for (const auto& [reported, oldest] : claimant_) {
    const auto holder = holder_of_.find(reported);
    if (holder != holder_of_.end() && holder->second != oldest) revert(holder->second);
    holder_of_[reported] = oldest;
  }
}

void IdContinuity::handOver(double timestamp, const std::vector<Track>& tracks) {
  fresh_.clear();
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (reported_of_.count(tracks[t].id) == 0) fresh_.push_back(t);
  }
  handovers_.clear();
  for (const std::size_t t : fresh_) {
    const Track& track = tracks[t];
    const ClassGate& gate = gates_[classIndex(track.object_class)];
    for (const auto& [reported, last] : last_box_) {
      const double gap = timestamp - last.time;
      // An id reported in this frame is not vanished.
      if (last.object_class != track.object_class || !(gap > 0.0) || gap > config_.max_gap ||
          claimant_.count(reported) > 0) {
        continue;
      }
      const Eigen::Vector2d expected = config_.predict_motion
                                           ? Eigen::Vector2d(last.position + last.velocity * gap)
                                           : last.position;
      const double distance = (track.box.center.head<2>() - expected).norm();
      if (distance <= gate.max_speed * gap + gate.detection_margin) {
        handovers_.push_back({distance, t, reported});
      }
    }
  }
  // Nearest pairs first; ties by position and id, so the result does not depend on hash order.
  std::sort(handovers_.begin(), handovers_.end(), [](const Handover& a, const Handover& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.track != b.track ? a.track < b.track : a.reported < b.reported;
  });
  for (const Handover& handover : handovers_) {
    const std::uint32_t internal = tracks[handover.track].id;
    if (reported_of_.count(internal) > 0 || claimant_.count(handover.reported) > 0) continue;
    reported_of_[internal] = handover.reported;
    holder_of_[handover.reported] = internal;
    claimant_[handover.reported] = internal;  // taken in this frame
  }
  for (const std::size_t t : fresh_) {
    if (reported_of_.count(tracks[t].id) == 0) revert(tracks[t].id);
  }
}

void IdContinuity::forget(double timestamp, double forget_after) {
  for (auto last = last_box_.begin(); last != last_box_.end();) {
    last = timestamp - last->second.time > config_.max_gap ? last_box_.erase(last) : ++last;
  }
  for (auto seen = last_seen_.begin(); seen != last_seen_.end();) {
    if (timestamp - seen->second <= forget_after) {
      ++seen;
      continue;
    }
    const std::uint32_t reported = reported_of_.at(seen->first);
    const auto holder = holder_of_.find(reported);
    if (holder != holder_of_.end() && holder->second == seen->first) holder_of_.erase(holder);
    reported_of_.erase(seen->first);
    seen = last_seen_.erase(seen);
  }
}

}  // namespace ogr3mot
