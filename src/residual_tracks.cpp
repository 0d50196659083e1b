#include "ogr3mot/residual_tracks.h"

#include <algorithm>
#include <utility>

namespace ogr3mot {

ResidualTracks::ResidualTracks(ResidualTracksConfig config,
                               const std::array<ClassGate, kNumObjectClasses>& gates)
    : config_(config), gates_(gates) {}

void ResidualTracks::step(const std::vector<Detection>& detections,
                          const std::vector<std::size_t>& unclaimed,
                          const std::vector<double>& scores, double dt,
                          const std::function<std::uint32_t()>& new_id, std::vector<Track>& out) {
  links_.clear();
  for (std::size_t c = 0; c < unclaimed.size(); ++c) {
    const Detection& detection = detections[unclaimed[c]];
    const ClassGate& gate = gates_[classIndex(detection.object_class)];
    const double reach = gate.max_speed * dt + gate.detection_margin;
    for (std::size_t l = 0; l < last_.size(); ++l) {
      if (last_[l].object_class != detection.object_class) continue;
      const double distance = (detection.box.center.head<2>() - last_[l].position).norm();
      if (distance <= reach) links_.push_back({distance, c, l});
    }
  }
  // Nearest pairs first; ties in input order, so the result does not depend on the sort.
  std::sort(links_.begin(), links_.end(), [](const Link& a, const Link& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.current != b.current ? a.current < b.current : a.last < b.last;
  });
  current_.assign(unclaimed.size(), Residual{});
  last_taken_.assign(last_.size(), false);
  for (const Link& link : links_) {
    if (current_[link.current].hits > 0 || last_taken_[link.last]) continue;
    last_taken_[link.last] = true;
    current_[link.current] = last_[link.last];
    current_[link.current].age += dt;
  }
  for (std::size_t c = 0; c < unclaimed.size(); ++c) {
    const Detection& detection = detections[unclaimed[c]];
    Residual& residual = current_[c];
    if (residual.hits == 0) residual.id = new_id();
    residual.object_class = detection.object_class;
    residual.detection = unclaimed[c];
    residual.position = detection.box.center.head<2>();
    residual.score_sum += scores[c];
    ++residual.hits;

    Track track;
    track.id = residual.id;
    track.box = detection.box;
    if (detection.has_velocity) track.velocity.head<2>() = detection.velocity;
    track.object_class = detection.object_class;
    track.tracking_score = config_.score_scale * residual.score_sum / residual.hits;
    track.age = residual.age;
    track.hits = residual.hits;
    track.confirmed = false;
    out.push_back(track);
  }
  std::swap(last_, current_);
}

std::optional<std::uint32_t> ResidualTracks::idOf(std::size_t index) const {
  for (const Residual& residual : last_) {
    if (residual.detection == index) return residual.id;
  }
  return std::nullopt;
}

void ResidualTracks::retire(const std::vector<std::uint32_t>& ids) {
  last_.erase(std::remove_if(last_.begin(), last_.end(),
                             [&](const Residual& residual) {
                               return std::find(ids.begin(), ids.end(), residual.id) != ids.end();
                             }),
              last_.end());
}

}  // namespace ogr3mot
