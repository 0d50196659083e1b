#include "ogr3mot/tracking_results_reader.h"

#include <fstream>
#include <nlohmann/json.hpp>

namespace ogr3mot {

namespace {

class TrackIds {
 public:
  std::uint32_t of(const std::string& tracking_id) {
    const auto found = ids_.find(tracking_id);
    if (found != ids_.end()) return found->second;
    const std::size_t cut = tracking_id.rfind('_');
    const std::string tail = cut == std::string::npos ? tracking_id : tracking_id.substr(cut + 1);
    std::uint32_t id = next_++;
    if (!tail.empty() && tail.find_first_not_of("0123456789") == std::string::npos &&
        tail.size() < 10) {
      id = static_cast<std::uint32_t>(std::stoul(tail));
    }
    return ids_[tracking_id] = id;
  }

 private:
  std::unordered_map<std::string, std::uint32_t> ids_;
  std::uint32_t next_ = 1u << 30;  // far from the numbered ids
};

}  // namespace

std::unordered_map<std::string, std::vector<Track>> readTrackingResults(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TrackingResultsError(path + ": cannot read the tracking results");
  nlohmann::json root;
  try {
    in >> root;
  } catch (const nlohmann::json::exception& error) {
    throw TrackingResultsError(path + ": not JSON: " + error.what());
  }
  if (!root.contains("results") || !root["results"].is_object()) {
    throw TrackingResultsError(path + ": no 'results' object (not a nuScenes tracking submission)");
  }
  std::unordered_map<std::string, std::vector<Track>> out;
  TrackIds ids;
  for (const auto& [token, boxes] : root["results"].items()) {
    std::vector<Track>& tracks = out[token];
    for (const auto& b : boxes) {
      try {
        Track track;
        const auto t = b.at("translation"), s = b.at("size"), r = b.at("rotation");
        track.box.center = {t.at(0).get<double>(), t.at(1).get<double>(), t.at(2).get<double>()};
        track.box.width = s.at(0).get<double>();
        track.box.length = s.at(1).get<double>();
        track.box.height = s.at(2).get<double>();
        track.box.yaw = yawOfQuaternion(r.at(0), r.at(1), r.at(2), r.at(3));
        track.id = ids.of(b.at("tracking_id").get<std::string>());
        const std::string name = b.at("tracking_name").get<std::string>();
        const std::optional<ObjectClass> object_class = classFromName(name);
        if (!object_class)
          throw TrackingResultsError(path + ": sample " + token + ": unknown class '" + name + "'");
        track.object_class = *object_class;
        track.tracking_score = b.value("tracking_score", 0.0);
        track.confirmed = b.value("confirmed", true);
        tracks.push_back(track);
      } catch (const nlohmann::json::exception& error) {
        throw TrackingResultsError(path + ": sample " + token + ": bad box: " + error.what());
      }
    }
  }
  return out;
}

}  // namespace ogr3mot
