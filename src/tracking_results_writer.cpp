#include "ogr3mot/tracking_results_writer.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace ogr3mot {

TrackingResultsWriter::TrackingResultsWriter(const std::string& path,
                                             std::size_t max_boxes_per_sample)
    : path_(path), out_(path), max_boxes_(max_boxes_per_sample) {
  if (!out_) throw std::runtime_error(path + ": cannot write the tracking results");
  out_ << R"({"meta":{"use_camera":false,"use_lidar":true,"use_radar":false,"use_map":false,)"
       << R"("use_external":false},"results":{)";
}

TrackingResultsWriter::~TrackingResultsWriter() {
  // Reached without close() only on an error path, whose own error is the one to report: the
  // file is ended as far as it goes, and a destructor never throws.
  finish();
}

void TrackingResultsWriter::addSample(const std::string& sample_token, const std::string& scene,
                                      const std::vector<Track>& tracks) {
  if (!tokens_.insert(sample_token).second) {
    throw std::runtime_error(path_ + ": sample " + sample_token + " given twice (scene " + scene +
                             ")");
  }
  std::vector<const Track*> ranked;
  ranked.reserve(tracks.size());
  for (const Track& track : tracks) ranked.push_back(&track);
  std::stable_sort(ranked.begin(), ranked.end(), [](const Track* a, const Track* b) {
    return a->tracking_score > b->tracking_score;
  });
  if (ranked.size() > max_boxes_) {
    dropped_ += ranked.size() - max_boxes_;
    ranked.resize(max_boxes_);
  }
  nlohmann::json boxes = nlohmann::json::array();
  for (const Track* track : ranked) {
    const Box3D& box = track->box;
    boxes.push_back({
        {"sample_token", sample_token},
        {"translation", {box.center.x(), box.center.y(), box.center.z()}},
        {"size", {box.width, box.length, box.height}},
        {"rotation", {std::cos(box.yaw / 2.0), 0.0, 0.0, std::sin(box.yaw / 2.0)}},
        {"velocity", {track->velocity.x(), track->velocity.y()}},
        {"tracking_id", scene + "_" + std::to_string(track->id)},
        {"tracking_name", std::string(className(track->object_class))},
        {"tracking_score", track->tracking_score},
        // Ours, beside the devkit's keys (it reads only its own): false for boxes reported
        // only for ranking (Track::confirmed).
        {"confirmed", track->confirmed},
    });
  }
  if (samples_ > 0) out_ << ',';
  out_ << nlohmann::json(sample_token).dump() << ':' << boxes.dump();
  ++samples_;
}

bool TrackingResultsWriter::finish() noexcept {
  if (closed_) return true;
  closed_ = true;
  out_ << "}}\n";
  out_.close();
  return static_cast<bool>(out_);
}

void TrackingResultsWriter::close() {
  if (!finish()) throw std::runtime_error(path_ + ": writing the tracking results failed");
}

}  // namespace ogr3mot
