#include "ogr3mot/pipeline_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace ogr3mot {

namespace {

constexpr double kMaxNoise = 1e6;  // any Kalman noise entry above this is a typo, not a model

// Typed access to one YAML mapping that remembers which keys were read, so leftovers (typos)
// can be reported.
class Section {
 public:
  Section(const std::string& file, std::string name, const YAML::Node& node)
      : file_(file), name_(std::move(name)), node_(node) {
    if (node_ && !node_.IsMap()) fail("must be a mapping");
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw ConfigError(file_ + ": " + name_ + ": " + problem);
  }

  template <typename T>
  void read(const char* key, T& value) {
    seen_.insert(key);
    if (!node_ || !node_[key]) return;
    try {
      value = node_[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(std::string("'") + key + "' has the wrong type");
    }
  }

  // A number that must be finite and within [low, high] (the documented range of the key).
  template <typename T>
  void readInRange(const char* key, T& value, T low, T high) {
    read(key, value);
    const double v = static_cast<double>(value);
    if (!std::isfinite(v) || v < static_cast<double>(low) || v > static_cast<double>(high)) {
      std::ostringstream problem;
      problem << "'" << key << "' must be within [" << low << ", " << high << "], not " << value;
      fail(problem.str());
    }
  }

  // A key whose value is one of the names of `choices`; `value` keeps its default when absent.
  template <typename Enum>
  void readChoice(const char* key, const std::map<std::string, Enum>& choices, Enum& value) {
    std::string name;
    for (const auto& [choice_name, choice] : choices) {
      if (choice == value) name = choice_name;
    }
    read(key, name);
    const auto found = choices.find(name);
    if (found == choices.end()) {
      std::string names;
      for (const auto& choice : choices)
        names += (names.empty() ? "'" : ", '") + choice.first + "'";
      fail(std::string("'") + key + "' must be one of " + names + ", not '" + name + "'");
    }
    value = found->second;
  }

  template <int N>
  void readVector(const char* key, Eigen::Matrix<double, N, 1>& value) {
    std::vector<double> list;
    read(key, list);
    if (!node_ || !node_[key]) return;
    if (list.size() != N) fail(std::string("'") + key + "' needs " + std::to_string(N) + " values");
    for (int k = 0; k < N; ++k) value(k) = list[static_cast<std::size_t>(k)];
  }

  bool has(const char* key) const { return node_ && node_[key]; }

  Section child(const char* key) {
    seen_.insert(key);
    return Section(file_, name_ + "." + key, node_ ? node_[key] : YAML::Node());
  }

  // Per-class subsections: every key must be a class name.
  template <typename Visit>
  void forEachClass(Visit visit) {
    if (!node_) return;
    for (const auto& entry : node_) {
      const std::string name = keyName(entry.first);
      const std::optional<ObjectClass> object_class = classFromName(name);
      if (!object_class) fail("unknown class '" + name + "'");
      seen_.insert(name);
      Section section(file_, name_ + "." + name, entry.second);
      visit(*object_class, section);
      section.finish();
    }
  }

  // A mapping key as text; a key that is not a plain scalar (`? [a, b]`, an empty `?`) is an
  // error (found by fuzz_config_loader: yaml-cpp's conversion error escaped the loader).
  std::string keyName(const YAML::Node& key) const {
    if (!key.IsScalar()) fail("a key that is not a plain name");
    return key.Scalar();
  }

  // Refuses keys nothing read (typos) and keys given twice (YAML parsers keep one of the two
  // silently, and which one differs between them).
  void finish() const {
    if (!node_) return;
    std::set<std::string> keys;
    for (const auto& entry : node_) {
      const std::string key = keyName(entry.first);
      if (!keys.insert(key).second) fail("key '" + key + "' is given twice");
      if (seen_.count(key) == 0) fail("unknown key '" + key + "'");
    }
  }

 private:
  std::string file_;
  std::string name_;
  YAML::Node node_;
  std::set<std::string> seen_;
};

YAML::Node loadYaml(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(path + ": no such configuration file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& error) {
    throw ConfigError(path + ": not valid YAML: " + error.what());
  }
}

std::string besideFile(const std::string& file, const std::string& relative) {
  if (relative.empty() || std::filesystem::path(relative).is_absolute()) return relative;
  return (std::filesystem::path(file).parent_path() / relative).lexically_normal().string();
}

}  // namespace

void loadKalmanNoise(const std::string& path, KalmanConfig& config) {
  Section root(path, "kalman noise", loadYaml(path));
  root.read("correct_yaw_flips", config.correct_yaw_flips);
  root.read("measure_velocity", config.measure_velocity);
  std::string source;
  root.read("source", source);  // provenance written by the estimation script
  Section classes = root.child("classes");
  classes.forEachClass([&](ObjectClass object_class, Section& section) {
    KalmanClassNoise& noise = config.noise[classIndex(object_class)];
    section.readVector<kStateDim>("initial", noise.initial);
    section.readVector<kStateDim>("process_per_second", noise.process_per_second);
    section.readVector<kBoxMeasurementDim>("box_measurement", noise.box_measurement);
    section.readVector<2>("velocity_measurement", noise.velocity_measurement);
    for (const auto& [key, values] :
         {std::pair<const char*, Eigen::VectorXd>{"initial", noise.initial},
          {"process_per_second", noise.process_per_second},
          {"box_measurement", noise.box_measurement},
          {"velocity_measurement", noise.velocity_measurement}}) {
      if (!values.allFinite() || (values.array() <= 0.0).any() ||
          (values.array() > kMaxNoise).any()) {
        section.fail(std::string("'") + key + "' needs finite values in (0, 1e6]");
      }
    }
  });
  classes.finish();
  root.finish();
}

namespace {

std::map<std::string, TrackScore> trackScores() {
  return {{"detection", TrackScore::kDetection},
          {"classifier", TrackScore::kClassifier},
          {"geometric", TrackScore::kGeometric}};
}

// Applies one file's keys over `config`; `extends: other.yaml` applies that file first.
void applyPipelineFile(const std::string& path, PipelineConfig& config, int depth) {
  if (depth > 8) throw ConfigError(path + ": 'extends' nests too deep (a cycle?)");
  TrackerConfig& tracker = config.tracker;
  Section root(path, "top level", loadYaml(path));
  std::string base;
  root.read("extends", base);
  if (!base.empty()) applyPipelineFile(besideFile(path, base), config, depth + 1);
  const std::string previous_model = config.model_path;
  // Ranges (docs/parameters.md): window_frames and max_candidates_per_frame bound Algorithm 1's
  // exhaustive search, whose cost grows exponentially with both.
  root.readInRange<std::size_t>("window_frames", tracker.window_frames, 1, 12);
  root.readInRange("reset_on_jump_back", tracker.reset_on_jump_back, 0.0, 3600.0);
  root.read("output_coasting_tracks", tracker.output_coasting_tracks);
  root.readInRange("held_back_score_scale", tracker.held_back_score_scale, 1e-6, 1.0);
  root.read("report_tentative", tracker.report_tentative);
  root.readInRange("min_score", tracker.validator.min_score, kThresholdRange.low,
                   kThresholdRange.high);
  root.read("classifier", config.classifier);
  root.read("model_path", config.model_path);
  root.read("device", config.device);
  root.readInRange("cpu_threads", config.cpu_threads, 1, 64);
  root.read("cuda_graphs", config.cuda_graphs);
  root.readChoice("cuda_precision",
                  std::map<std::string, CudaPrecision>{{"fp32", CudaPrecision::kFp32},
                                                       {"tf32", CudaPrecision::kTf32}},
                  config.cuda_precision);
  if (config.model_path != previous_model) config.model_path = besideFile(path, config.model_path);

  Section residual = root.child("residual_tracks");
  residual.read("report", tracker.residual.report);
  residual.readInRange("score_scale", tracker.residual.score_scale, 1e-6, 1.0);
  residual.read("keep_id_at_birth", tracker.residual.keep_id_at_birth);
  residual.readChoice("score", trackScores(), tracker.residual.score);
  residual.finish();
  Section continuity = root.child("id_continuity");
  continuity.read("enabled", tracker.id_continuity.enabled);
  continuity.readInRange("max_gap", tracker.id_continuity.max_gap, 0.01, 10.0);
  continuity.read("predict_motion", tracker.id_continuity.predict_motion);
  continuity.finish();

  Section validator = root.child("validator");
  validator.readInRange("max_range", tracker.validator.max_range, 1.0, 1e4);
  validator.readInRange("max_box_size", tracker.validator.max_box_size, 0.1, 1e3);
  validator.readInRange("max_speed", tracker.validator.max_speed, 0.0, 1e3);
  validator.finish();

  Section budget = root.child("budget");
  budget.readInRange<std::size_t>("max_detections_per_class",
                                  tracker.budget.max_detections_per_class, 1, 10000);
  budget.readInRange<std::size_t>("max_detections_per_frame",
                                  tracker.budget.max_detections_per_frame, 1, 100000);
  budget.readInRange<std::size_t>("max_edges_per_node", tracker.graph.max_edges_per_node, 1, 1024);
  budget.readInRange<std::size_t>("max_tracks", tracker.updater.max_tracks, 1, 100000);
  budget.finish();

  Section graph = root.child("graph");
  graph.read("use_velocity", tracker.graph.use_velocity);
  graph.read("track_edges_same_class_only", tracker.graph.track_edges_same_class_only);
  graph.read("gate_track_edges", tracker.graph.gate_track_edges);
  graph.finish();

  Section updater = root.child("updater");
  const auto low = static_cast<float>(kThresholdRange.low);
  const auto high = static_cast<float>(kThresholdRange.high);
  updater.readInRange("node_threshold", tracker.updater.node_threshold, low, high);
  updater.readInRange("edge_threshold", tracker.updater.edge_threshold, low, high);
  updater.readInRange("birth_threshold", tracker.updater.birth_threshold, 0.0F, 1.0F);
  updater.readInRange("confirm_threshold", tracker.updater.confirm_threshold, 0.0F, 1.0F);
  updater.read("output_preliminary", tracker.updater.output_preliminary);
  updater.readInRange("max_time_since_update", tracker.updater.max_time_since_update,
                      kMaxTimeSinceUpdateRange.low, kMaxTimeSinceUpdateRange.high);
  updater.readInRange<std::size_t>("max_candidates_per_frame",
                                   tracker.updater.max_candidates_per_frame, 1, 8);
  updater.read("seed", tracker.updater.seed);
  updater.readChoice("matching",
                     std::map<std::string, Matching>{{"algorithm1", Matching::kAlgorithm1},
                                                     {"naive", Matching::kNaive},
                                                     {"mpn", Matching::kDetectionEdges}},
                     tracker.updater.matching);
  updater.readChoice("track_score", trackScores(), tracker.updater.track_score);
  updater.finish();

  Section duplicates = root.child("cross_class_duplicates");
  duplicates.read("suppress", tracker.duplicates.enabled);
  duplicates.readInRange("max_distance", tracker.duplicates.max_distance, 0.0, 100.0);
  duplicates.finish();

  Section heuristic = root.child("heuristic");
  heuristic.readInRange("min_active_score", config.heuristic.min_active_score, 0.0, 1.0);
  heuristic.finish();

  Section classes = root.child("classes");
  classes.forEachClass([&](ObjectClass object_class, Section& section) {
    ClassGate& gate = tracker.graph.gates[classIndex(object_class)];
    section.readInRange("max_speed", gate.max_speed, 0.0, 100.0);               // m/s
    section.readInRange("detection_margin", gate.detection_margin, 0.0, 50.0);  // m
    section.readInRange("track_edge_gate", gate.track_edge_gate, 0.0, 50.0);    // m
    std::optional<float>& birth = tracker.updater.class_birth_threshold[classIndex(object_class)];
    float threshold = birth.value_or(tracker.updater.birth_threshold);
    section.readInRange("birth_threshold", threshold, 0.0F, 1.0F);
    if (section.has("birth_threshold")) birth = threshold;
    std::optional<float>& node = tracker.updater.class_node_threshold[classIndex(object_class)];
    float node_threshold = node.value_or(tracker.updater.node_threshold);
    section.readInRange("node_threshold", node_threshold, low, high);
    if (section.has("node_threshold")) node = node_threshold;
  });
  classes.finish();

  std::string kalman_file;
  root.read("kalman_noise_file", kalman_file);
  root.finish();
  if (!kalman_file.empty()) loadKalmanNoise(besideFile(path, kalman_file), tracker.updater.kalman);
}

}  // namespace

PipelineConfig loadPipelineConfig(const std::string& path) {
  PipelineConfig config;
  applyPipelineFile(path, config, 0);
  return config;
}

}  // namespace ogr3mot
