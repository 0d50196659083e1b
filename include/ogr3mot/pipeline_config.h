#pragma once

#include <stdexcept>
#include <string>

#include "ogr3mot/compute_device.h"
#include "ogr3mot/heuristic_classifier.h"
#include "ogr3mot/tracker.h"

namespace ogr3mot {

// Everything one tracking pipeline is configured with, as read from one YAML file
// (config/tracker.yaml documents every key). The CLI and the ROS nodelet read the same file.
struct PipelineConfig {
  TrackerConfig tracker;
  HeuristicClassifierConfig heuristic;
  std::string classifier = "heuristic";  // heuristic | oracle | nmp
  std::string model_path;                // TorchScript model for nmp, relative to the YAML file
  std::string device = "cuda";           // cuda | cpu (cuda falls back to cpu)
  int cpu_threads = 1;                   // threads of the NMP classifier on the CPU
  bool cuda_graphs = true;               // NMP on CUDA: replay captured CUDA graphs
  CudaPrecision cuda_precision = CudaPrecision::kFp32;  // NMP on CUDA: fp32 | tf32
};

// A configuration file that cannot be used; the message names the file and the key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a pipeline YAML. Unknown keys are errors (a typo must not silently keep a default).
// `extends: base.yaml` reads that file first and overrides only the keys given here. The per-class
// Kalman noise comes from the file named by `kalman_noise_file`. Paths are relative to the file
// that names them.
PipelineConfig loadPipelineConfig(const std::string& path);

// Reads a per-class Kalman noise YAML (written by scripts/estimate_kalman_noise.py) into config.
void loadKalmanNoise(const std::string& path, KalmanConfig& config);

}  // namespace ogr3mot
