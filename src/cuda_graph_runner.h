#pragma once

// Built only with a CUDA libtorch (OGR3MOT_WITH_CUDA); internal to the libtorch boundary.
#include <ATen/cuda/CUDAGraph.h>
#include <c10/cuda/CUDAStream.h>

#include <map>
#include <memory>
#include <set>

#include "ogr3mot/graph_padding.h"
#include "ogr3mot/log_sink.h"
#include "ogr3mot/nmp_classifier.h"
#include "ogr3mot/torch_model.h"

namespace ogr3mot {

// Replays one CUDA graph per size bucket (graph_padding.h) instead of launching the NMP forward's
// kernels one by one: the pinned host inputs' copy to the GPU, the forward and the scores' copy
// back are one replay. Every bucket up to kWarmupRows rows is captured at construction, so no
// frame of a stream within it waits for a capture; a larger bucket is captured on its first
// graph, on the calling thread (capture mode thread-local, so other threads' CUDA work goes on).
// All buckets share one memory pool.
// A graph runs eagerly instead (classify() returns false; counted) when a bucket would exceed
// kMaxBucketRows or kMaxGraphs buckets are held (each logged the first time) or when its
// bucket's capture failed (logged once per bucket).
class CudaGraphRunner {
 public:
  static constexpr std::size_t kMaxGraphs = 32;
  static constexpr std::size_t kMaxBucketRows = 65536;
  // Buckets of 16 to 2,048 rows (8 graphs): KITTI-scale graphs need 64, nuScenes-scale ones 2,048.
  static constexpr std::size_t kWarmupRows = 2048;

  CudaGraphRunner(TorchModel& model, LogSink& log);
  ~CudaGraphRunner();

  bool classify(const TrackingGraph& graph, GraphScores& scores);
  const CudaGraphStats& stats() const { return stats_; }

 private:
  struct Captured;
  // The bucket's captured graph, capturing it on first use, with `graph` padded into padded_;
  // nullptr: run eagerly.
  Captured* capturedFor(const TrackingGraph& graph, const GraphBuckets& buckets);
  std::unique_ptr<Captured> capture(const TrackingGraph& padded, const GraphBuckets& buckets);

  TorchModel& model_;
  LogSink& log_;
  decltype(at::cuda::graph_pool_handle()) pool_;  // the type moved between c10 namespaces
  c10::cuda::CUDAStream stream_;  // captures and replays run on it, never on the default stream
  std::map<GraphBuckets, std::unique_ptr<Captured>> captured_;
  std::set<GraphBuckets> failed_;
  TrackingGraph padded_;  // reused: no allocation per frame once every bucket is captured
  bool warned_too_large_ = false;
  bool warned_cache_full_ = false;
  CudaGraphStats stats_;
};

}  // namespace ogr3mot
