#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "ogr3mot/pipeline_config.h"

using namespace ogr3mot;
namespace fs = std::filesystem;

namespace {
class PipelineConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(OGR3MOT_TEST_BINARY_DIR) / "config_test";
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  fs::path dir_;
};

std::string errorOf(const std::string& path) {
  try {
    loadPipelineConfig(path);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}
}  // namespace

TEST_F(PipelineConfigTest, ShippedConfigsLoad) {
  const fs::path config_dir = fs::path(OGR3MOT_SOURCE_DIR) / "config";
  const PipelineConfig nuscenes = loadPipelineConfig((config_dir / "tracker.yaml").string());
  EXPECT_TRUE(nuscenes.tracker.graph.use_velocity);
  EXPECT_EQ(nuscenes.tracker.window_frames, 3u);
  EXPECT_DOUBLE_EQ(nuscenes.tracker.graph.gates[classIndex(ObjectClass::kPedestrian)].max_speed,
                   3.0);
  EXPECT_DOUBLE_EQ(
      nuscenes.tracker.updater.kalman.noise[classIndex(ObjectClass::kCar)].velocity_measurement(0),
      0.5);
  const PipelineConfig kitti = loadPipelineConfig((config_dir / "tracker_kitti.yaml").string());
  EXPECT_FALSE(kitti.tracker.graph.use_velocity);
  EXPECT_FALSE(kitti.tracker.output_coasting_tracks);
  EXPECT_TRUE(nuscenes.tracker.output_coasting_tracks);
  EXPECT_FALSE(nuscenes.tracker.residual.report);  // off unless a config turns it on
  EXPECT_DOUBLE_EQ(nuscenes.tracker.residual.score_scale, 0.01);
  EXPECT_FALSE(nuscenes.tracker.id_continuity.enabled);
  EXPECT_DOUBLE_EQ(nuscenes.tracker.id_continuity.max_gap, 0.35);
  EXPECT_FALSE(nuscenes.tracker.report_tentative);
  const PipelineConfig default_model =
      loadPipelineConfig((config_dir / "synthetic_nmp.yaml").string());
  EXPECT_TRUE(default_model.tracker.report_tentative);
  EXPECT_FLOAT_EQ(default_model.tracker.updater.birth_threshold, 0.4F);
  EXPECT_FLOAT_EQ(default_model.tracker.updater.confirm_threshold, 0.5F);
  EXPECT_DOUBLE_EQ(kitti.tracker.graph.gates[classIndex(ObjectClass::kBus)].detection_margin, 3.0);
}

TEST_F(PipelineConfigTest, ExtendsOverridesOnlyTheGivenKeysAndPathsAreRelative) {
  write("noise.yaml", "classes:\n  car:\n    velocity_measurement: [0.7, 0.8]\n");
  write("base.yaml",
        "window_frames: 4\nmodel_path: models/m.pt\nkalman_noise_file: noise.yaml\n"
        "cuda_precision: tf32\nresidual_tracks: {report: true, keep_id_at_birth: true, score: "
        "geometric}\n"
        "id_continuity: {enabled: true, max_gap: 0.5, predict_motion: true}\n"
        "classes:\n  car: {max_speed: 11.0, track_edge_gate: 3.0}\n  pedestrian: {birth_threshold: "
        "0.4, node_threshold: 0.2}\n");
  fs::create_directories(dir_ / "derived");
  const std::string derived =
      write("derived/child.yaml", "extends: ../base.yaml\nclasses:\n  car: {max_speed: 12.0}\n");
  const PipelineConfig config = loadPipelineConfig(derived);
  EXPECT_EQ(config.tracker.window_frames, 4u);
  EXPECT_EQ(config.cuda_precision, CudaPrecision::kTf32);
  EXPECT_TRUE(config.tracker.residual.report);
  EXPECT_TRUE(config.tracker.residual.keep_id_at_birth);
  EXPECT_EQ(config.tracker.residual.score, TrackScore::kGeometric);
  EXPECT_TRUE(config.tracker.id_continuity.enabled);
  EXPECT_DOUBLE_EQ(config.tracker.id_continuity.max_gap, 0.5);
  EXPECT_TRUE(config.tracker.id_continuity.predict_motion);
  const ClassGate& car = config.tracker.graph.gates[classIndex(ObjectClass::kCar)];
  EXPECT_DOUBLE_EQ(car.max_speed, 12.0);
  EXPECT_DOUBLE_EQ(car.track_edge_gate, 3.0);
  const auto& births = config.tracker.updater.class_birth_threshold;
  EXPECT_EQ(births[classIndex(ObjectClass::kPedestrian)], 0.4F);    // kept through extends
  EXPECT_FALSE(births[classIndex(ObjectClass::kCar)].has_value());  // updater.birth_threshold
  const auto& nodes = config.tracker.updater.class_node_threshold;
  EXPECT_EQ(nodes[classIndex(ObjectClass::kPedestrian)], 0.2F);
  EXPECT_FALSE(nodes[classIndex(ObjectClass::kCar)].has_value());  // updater.node_threshold
  EXPECT_EQ(config.model_path, (dir_ / "models/m.pt").string());
  EXPECT_DOUBLE_EQ(
      config.tracker.updater.kalman.noise[classIndex(ObjectClass::kCar)].velocity_measurement(1),
      0.8);
}

TEST_F(PipelineConfigTest, MistakesAreErrorsNamingFileAndKey) {
  const std::string typo = write("typo.yaml", "updater:\n  max_time_since_updat: 2.0\n");
  EXPECT_NE(errorOf(typo).find("typo.yaml: top level.updater: unknown key 'max_time_since_updat'"),
            std::string::npos);
  // Found by fuzz_config_loader: yaml-cpp's conversion error escaped the loader.
  const std::string complex_key = write("complex_key.yaml", "? [window_frames, 3]\n: 1\n");
  EXPECT_NE(errorOf(complex_key).find("a key that is not a plain name"), std::string::npos);
  const std::string empty_key = write("empty_key.yaml", "?\nclasses: {}\n");
  EXPECT_NE(errorOf(empty_key).find("a key that is not a plain name"), std::string::npos);
  const std::string twice =
      write("twice.yaml", "updater:\n  node_threshold: 0.4\n  node_threshold: 0.6\n");
  EXPECT_NE(
      errorOf(twice).find("twice.yaml: top level.updater: key 'node_threshold' is given twice"),
      std::string::npos);
  const std::string twice_class =
      write("twice_class.yaml", "classes:\n  car: {max_speed: 3, max_speed: 4}\n");
  EXPECT_NE(errorOf(twice_class).find("key 'max_speed' is given twice"), std::string::npos);
  const std::string bad_class = write("class.yaml", "classes:\n  van: {max_speed: 3}\n");
  EXPECT_NE(errorOf(bad_class).find("unknown class 'van'"), std::string::npos);
  const std::string bad_type = write("type.yaml", "window_frames: three\n");
  EXPECT_NE(errorOf(bad_type).find("'window_frames' has the wrong type"), std::string::npos);
  const std::string bad_noise = write("noise_user.yaml", "kalman_noise_file: short.yaml\n");
  write("short.yaml", "classes:\n  car:\n    initial: [1, 2]\n");
  EXPECT_NE(errorOf(bad_noise).find("'initial' needs 11 values"), std::string::npos);
  EXPECT_NE(errorOf((dir_ / "missing.yaml").string()).find("no such configuration file"),
            std::string::npos);
  const std::string loop = write("loop.yaml", "extends: loop.yaml\n");
  EXPECT_NE(errorOf(loop).find("cycle"), std::string::npos);
  const std::string matching = write("matching.yaml", "updater:\n  matching: hungarian\n");
  EXPECT_NE(errorOf(matching).find(
                "'matching' must be one of 'algorithm1', 'mpn', 'naive', not 'hungarian'"),
            std::string::npos);
  // Values that parse but would corrupt results or hang the search are refused with their range.
  for (const auto& [yaml, message] : std::vector<std::pair<std::string, std::string>>{
           {"window_frames: 40\n", "'window_frames' must be within [1, 12], not 40"},
           {"cpu_threads: 0\n", "'cpu_threads' must be within [1, 64], not 0"},
           {"updater:\n  max_candidates_per_frame: 100\n",
            "'max_candidates_per_frame' must be within [1, 8]"},
           {"updater:\n  node_threshold: .nan\n",
            "'node_threshold' must be within [0, 1], not nan"},
           {"updater:\n  edge_threshold: -0.1\n", "'edge_threshold' must be within [0, 1]"},
           {"updater:\n  max_time_since_update: -1\n", "'max_time_since_update' must be within"},
           {"min_score: 2\n", "'min_score' must be within [0, 1], not 2"},
           {"held_back_score_scale: 0\n", "'held_back_score_scale' must be within [1e-06, 1]"},
           {"residual_tracks: {score_scale: 2}\n", "'score_scale' must be within [1e-06, 1]"},
           {"residual_tracks: {reprot: true}\n", "unknown key 'reprot'"},
           {"id_continuity: {max_gap: 0}\n", "'max_gap' must be within [0.01, 10]"},
           {"residual_tracks: {score: node}\n", "'score' must be one of"},
           {"classes:\n  car: {track_edge_gate: -3}\n", "'track_edge_gate' must be within [0, 50]"},
           {"classes:\n  car: {max_speed: 1e308}\n", "'max_speed' must be within [0, 100]"},
           {"classes:\n  car: {birth_threshold: 1.5}\n", "'birth_threshold' must be within [0, 1]"},
           {"classes:\n  bicycle: {node_threshold: .nan}\n",
            "'node_threshold' must be within [0, 1], not nan"}}) {
    EXPECT_NE(errorOf(write("range.yaml", yaml)).find(message), std::string::npos) << yaml;
  }
  write("nan_noise.yaml", "classes:\n  car:\n    velocity_measurement: [.nan, 1]\n");
  const std::string bad_variance =
      write("noise_nan_user.yaml", "kalman_noise_file: nan_noise.yaml\n");
  EXPECT_NE(errorOf(bad_variance).find("'velocity_measurement' needs finite values in (0, 1e6]"),
            std::string::npos);
  const std::string track_score = write("score.yaml", "updater:\n  track_score: best\n");
  EXPECT_NE(errorOf(track_score)
                .find("'track_score' must be one of 'classifier', 'detection', 'geometric'"),
            std::string::npos);
  const std::string precision = write("precision.yaml", "cuda_precision: bf16\n");
  EXPECT_NE(errorOf(precision).find("'cuda_precision' must be one of 'fp32', 'tf32', not 'bf16'"),
            std::string::npos);
}
