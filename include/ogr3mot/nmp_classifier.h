#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>

#include "ogr3mot/classifier.h"
#include "ogr3mot/compute_device.h"
#include "ogr3mot/log_sink.h"
#include "ogr3mot/model_errors.h"

namespace ogr3mot {

// What a loaded model says about itself (attributes written by scripts/train.py).
struct NmpModelInfo {
  int feature_schema_version = 0;
  int window_frames = 0;
  int iterations = 0;
  bool use_velocity = true;
  bool velocity_optional = false;  // trained with and without velocities: runs under either
  std::string weights_sha256;      // of the loaded weights, computed at load
};

struct NmpClassifierOptions {
  int cpu_threads = 1;      // libtorch's and BLAS's threads on the CPU (process-wide)
  bool cuda_graphs = true;  // on CUDA: replay captured CUDA graphs of padded graphs
  CudaPrecision cuda_precision = CudaPrecision::kFp32;  // process-wide, as cpu_threads
};

// What the CUDA-graph path did (all zero without it).
struct CudaGraphStats {
  std::size_t captured = 0;    // buckets captured
  std::size_t replays = 0;     // graphs classified by a replay
  std::size_t eager_runs = 0;  // graphs that ran eagerly: too large, cache full, capture failed
  double capture_ms = 0.0;     // time spent capturing, all buckets
};

// The learned classifier: the TorchScript NMP network of Sec. 3.2 on CUDA or the CPU. On the CPU
// the graph's arrays go to the model without conversion (from_blob); on CUDA they are packed into
// one pinned staging buffer and sent with one host->device copy. One forward per frame, one copy
// of the three score vectors back; the staging buffers only grow (the forward's activations come
// from libtorch's allocators). Loading refuses a model whose feature schema, window length,
// velocity setting or class list differ from this build and config, or whose weights no longer
// match their export digest, with a message that says which (a model trained on detectors with
// and without velocities also runs under a config without them). With `cuda_graphs` on CUDA, a
// graph is padded to its size bucket and classified by replaying that bucket's captured CUDA
// graph (cuda_graph_runner.h), the same scores in one launch. Needs no PCL: builds on a machine
// with only libtorch (test/device); this header needs no libtorch either.
class NmpClassifier : public Classifier {
 public:
  NmpClassifier(const std::string& model_path, ComputeDevice device, std::size_t window_frames,
                bool use_velocity, LogSink& log, NmpClassifierOptions options = {});
  ~NmpClassifier() override;

  using Classifier::classify;
  void classify(const TrackingGraph& graph, GraphScores& scores) override;

  const NmpModelInfo& info() const { return info_; }
  bool onCuda() const;
  std::string computeDevice() const override;
  std::string weightsDigest() const override { return info_.weights_sha256; }
  CudaGraphStats cudaGraphStats() const;

 private:
  class Runtime;  // the TorchScript module and its staging buffers (libtorch)
  std::unique_ptr<Runtime> runtime_;
  NmpModelInfo info_;
};

}  // namespace ogr3mot
