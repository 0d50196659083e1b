#include "cuda_graph_runner.h"

#include <c10/cuda/CUDAGuard.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "model_io.h"

namespace ogr3mot {

namespace {

std::string describe(const GraphBuckets& buckets) {
  return std::to_string(buckets[0]) + " detections, " + std::to_string(buckets[1]) +
         " track nodes, " + std::to_string(buckets[2]) + " detection edges, " +
         std::to_string(buckets[3]) + " track edges";
}

// Where each head's scores start in the captured output (the heads' bucket rows, concatenated).
std::array<std::size_t, 3> headOffsets(const GraphBuckets& buckets) {
  return {0, buckets[0], buckets[0] + buckets[2]};
}

}  // namespace

struct CudaGraphRunner::Captured {
  at::cuda::CUDAGraph graph;
  torch::Tensor host_in;    // pinned bytes, staging layout of the padded graph (model_io.h)
  torch::Tensor device_in;  // the same bytes on the GPU; the captured forward reads them
  torch::Tensor host_out;   // pinned float32: detection, detection-edge, track-edge scores
};

CudaGraphRunner::CudaGraphRunner(TorchModel& model, LogSink& log)
    : model_(model),
      log_(log),
      pool_(at::cuda::graph_pool_handle()),
      stream_(c10::cuda::getStreamFromPool(/*isHighPriority=*/false, model.device().index())) {
  // An empty graph padded to a bucket is all padding: a valid graph of exactly that size.
  const TrackingGraph empty;
  for (std::size_t rows = 16; rows <= kWarmupRows; rows *= 2)
    capturedFor(empty, {rows, rows, rows, rows});
  log_.log(LogLevel::kInfo, "captured " + std::to_string(stats_.captured) + " CUDA graphs (16 to " +
                                std::to_string(kWarmupRows) + " rows) in " +
                                std::to_string(static_cast<int>(stats_.capture_ms)) +
                                " ms at load");
}

CudaGraphRunner::~CudaGraphRunner() = default;

std::unique_ptr<CudaGraphRunner::Captured> CudaGraphRunner::capture(const TrackingGraph& padded,
                                                                    const GraphBuckets& buckets) {
  auto captured = std::make_unique<Captured>();
  const InputArrays arrays = inputArrays(padded);
  const auto bytes = static_cast<std::int64_t>(stagedBytes(arrays));
  const auto in_bytes = torch::TensorOptions().dtype(torch::kUInt8);
  captured->host_in = torch::empty({bytes}, in_bytes.pinned_memory(true));
  captured->device_in = torch::empty({bytes}, in_bytes.device(model_.device()));
  stage(arrays, captured->host_in.data_ptr<std::uint8_t>());
  const std::vector<c10::IValue> inputs =
      stagedInputs(arrays, captured->device_in.data_ptr<std::uint8_t>(), model_.device());
  const std::array<std::size_t, 3> rows = {buckets[0], buckets[2], buckets[3]};
  captured->host_out =
      torch::empty({static_cast<std::int64_t>(rows[0] + rows[1] + rows[2])},
                   torch::TensorOptions().dtype(torch::kFloat32).pinned_memory(true));

  const c10::cuda::CUDAStreamGuard on_stream(stream_);
  captured->device_in.copy_(captured->host_in, /*non_blocking=*/true);
  // TorchScript's first runs profile and optimise the forward: off the capture.
  for (int k = 0; k < 3; ++k) checkedOutputs(model_.forward(inputs), rows);
  stream_.synchronize();
  captured->graph.capture_begin(pool_, cudaStreamCaptureModeThreadLocal);
  try {
    captured->device_in.copy_(captured->host_in, /*non_blocking=*/true);
    const auto [detection, detection_edge, track_edge] =
        checkedOutputs(model_.forward(inputs), rows);
    captured->host_out.copy_(torch::cat({detection, detection_edge, track_edge}),
                             /*non_blocking=*/true);
  } catch (...) {
    captured->graph.capture_end();  // ends the stream's capture before the error goes on
    throw;
  }
  captured->graph.capture_end();
  return captured;
}

CudaGraphRunner::Captured* CudaGraphRunner::capturedFor(const TrackingGraph& graph,
                                                        const GraphBuckets& buckets) {
  const auto found = captured_.find(buckets);
  if (found != captured_.end()) {
    padGraph(graph, buckets, padded_);
    return found->second.get();
  }
  if (failed_.count(buckets) > 0) return nullptr;
  const bool too_large = *std::max_element(buckets.begin(), buckets.end()) > kMaxBucketRows;
  if (too_large || captured_.size() >= kMaxGraphs) {
    bool& warned = too_large ? warned_too_large_ : warned_cache_full_;
    if (!warned) {
      log_.log(LogLevel::kWarn,
               "a graph of " + describe(buckets) + " runs eagerly: " +
                   (too_large ? "larger than the largest CUDA-graph bucket (" +
                                    std::to_string(kMaxBucketRows) + " rows)"
                              : "all " + std::to_string(kMaxGraphs) + " CUDA graphs are in use") +
                   "; such graphs are counted, not logged again");
      warned = true;
    }
    return nullptr;
  }
  padGraph(graph, buckets, padded_);
  const auto start = std::chrono::steady_clock::now();
  try {
    Captured* captured = captured_.emplace(buckets, capture(padded_, buckets)).first->second.get();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats_.capture_ms += ms;
    ++stats_.captured;
    log_.log(LogLevel::kDebug, "captured a CUDA graph for " + describe(buckets) + " in " +
                                   std::to_string(static_cast<int>(ms)) + " ms (" +
                                   std::to_string(captured_.size()) + " of " +
                                   std::to_string(kMaxGraphs) + ")");
    return captured;
  } catch (const std::exception& error) {
    failed_.insert(buckets);
    log_.log(LogLevel::kWarn, "CUDA graph capture failed for a bucket of " + describe(buckets) +
                                  "; graphs of this size run eagerly: " + error.what());
    return nullptr;
  }
}

bool CudaGraphRunner::classify(const TrackingGraph& graph, GraphScores& scores) {
  const GraphBuckets buckets = bucketsFor(graph);
  Captured* found = capturedFor(graph, buckets);
  if (found == nullptr) {
    ++stats_.eager_runs;
    return false;
  }
  Captured& captured = *found;
  stage(inputArrays(padded_), captured.host_in.data_ptr<std::uint8_t>());
  {
    const c10::cuda::CUDAStreamGuard on_stream(stream_);
    captured.graph.replay();
    stream_.synchronize();  // host_out is complete, and host_in free for the next graph
  }
  const float* values = captured.host_out.data_ptr<float>();
  const std::array<std::size_t, 3> offsets = headOffsets(buckets);
  const std::array<std::size_t, 3> rows = scoredRows(graph);
  scores.detection.assign(values + offsets[0], values + offsets[0] + rows[0]);
  scores.detection_edge.assign(values + offsets[1], values + offsets[1] + rows[1]);
  scores.track_edge.assign(values + offsets[2], values + offsets[2] + rows[2]);
  ++stats_.replays;
  return true;
}

}  // namespace ogr3mot
