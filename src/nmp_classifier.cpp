#include "ogr3mot/nmp_classifier.h"

#include <openssl/evp.h>

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "model_io.h"
#include "ogr3mot/object_class.h"
#include "ogr3mot/torch_model.h"

#ifdef OGR3MOT_WITH_CUDA
#include "cuda_graph_runner.h"
#endif

namespace ogr3mot {

namespace {

template <typename T>
T attribute(const torch::jit::Module& module, const std::string& path, const char* name) {
  if (!module.hasattr(name)) {
    throw ModelLoadError("model '" + path + "' has no '" + name +
                         "' attribute: not a model exported by scripts/train.py");
  }
  try {
    return module.attr(name).to<T>();
  } catch (const c10::Error&) {  // an attribute of another type: c10's internal assert
    throw ModelLoadError("model '" + path + "': attribute '" + name + "' has the wrong type (" +
                         module.attr(name).tagKind() + ")");
  }
}

// SHA-256 over the state dict in name order (parameters and buffers): each entry's name, a zero
// byte, its float32 values; scripts/ogr3mot_tools/nmp.py weights_digest() writes the same.
std::string weightsDigest(const torch::jit::Module& module) {
  std::map<std::string, torch::Tensor> entries;
  for (const auto& parameter : module.named_parameters(/*recurse=*/true))
    entries[parameter.name] = parameter.value;
  for (const auto& buffer : module.named_buffers(/*recurse=*/true))
    entries[buffer.name] = buffer.value;
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(),
                                                                        EVP_MD_CTX_free);
  EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr);
  for (const auto& [name, tensor] : entries) {
    EVP_DigestUpdate(context.get(), name.c_str(), name.size() + 1);  // with its terminating zero
    const torch::Tensor values = tensor.to(torch::kCPU, torch::kFloat32).contiguous();
    EVP_DigestUpdate(context.get(), values.data_ptr(), values.numel() * sizeof(float));
  }
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(context.get(), digest, &length);
  std::ostringstream hex;
  for (unsigned int k = 0; k < length; ++k)
    hex << std::hex << std::setw(2) << std::setfill('0') << int{digest[k]};
  return hex.str();
}

// A model exported with a weights digest must still have those weights (a file damaged in
// copying or edited by hand is refused); one exported before digests loads with a warning.
// Returns the digest of the loaded weights.
std::string checkWeights(const torch::jit::Module& module, const std::string& path, LogSink& log) {
  const std::string recorded = module.hasattr("weights_sha256")
                                   ? attribute<std::string>(module, path, "weights_sha256")
                                   : "";
  const std::string actual = weightsDigest(module);
  if (recorded.empty()) {
    log.log(LogLevel::kWarn, "model '" + path +
                                 "' carries no weights digest (exported before it was "
                                 "recorded): its weights are not checked");
    return actual;
  }
  if (actual != recorded) {
    throw ModelLoadError("model '" + path +
                         "': its weights do not match the digest recorded at export (" +
                         recorded.substr(0, 12) + "..., now " + actual.substr(0, 12) +
                         "...): the file was changed after export");
  }
  return actual;
}

}  // namespace

class NmpClassifier::Runtime {
 public:
  Runtime(const std::string& model_path, ComputeDevice device, LogSink& log,
          const NmpClassifierOptions& options)
      : model(model_path, device, log, options.cpu_threads) {
    setCudaPrecision(options.cuda_precision, log);
  }

  // The model's inputs over the graph's arrays (CPU) or over one staged copy of them (CUDA).
  std::vector<c10::IValue> inputs(const TrackingGraph& graph) {
    const InputArrays arrays = inputArrays(graph);
    return model.onCuda() ? inputsOnCuda(arrays) : inputsInPlace(arrays, model.device());
  }

  // The CUDA-graph path where it is on and the graph fits it; false: classify eagerly.
  bool replay(const TrackingGraph& graph, GraphScores& scores);
  CudaGraphStats stats() const;
  // Call once the model is warmed up eagerly, so that a capture never sees its first runs.
  void startCudaGraphs(bool wanted, LogSink& log);
  // Before the warm-up and any capture: a captured graph keeps the kernels chosen then.
  void setCudaPrecision(CudaPrecision precision, LogSink& log);

  TorchModel model;

 private:
  std::vector<c10::IValue> inputsOnCuda(const InputArrays& arrays);

#ifdef OGR3MOT_WITH_CUDA
  std::unique_ptr<CudaGraphRunner> graphs_;
#endif
  torch::Tensor host_staging_;    // pinned, bytes
  torch::Tensor device_staging_;  // on the model's GPU, bytes
};

void NmpClassifier::Runtime::setCudaPrecision(CudaPrecision precision, LogSink& log) {
  const bool tf32 = precision == CudaPrecision::kTf32;
  if (!model.onCuda()) {
    if (tf32) log.log(LogLevel::kDebug, "cuda_precision tf32: the model runs on the CPU, fp32");
    return;
  }
  // Set either way: fp32 must not inherit TF32 from another user of the process.
  at::globalContext().setAllowTF32CuBLAS(tf32);
  at::globalContext().setAllowTF32CuDNN(tf32);
}

void NmpClassifier::Runtime::startCudaGraphs(bool wanted, LogSink& log) {
  if (!wanted) return;
  if (!model.onCuda()) {
    // On by default; a CPU model (asked for, or the fallback without a GPU, logged already) has
    // no use for it.
    log.log(LogLevel::kDebug, "cuda_graphs is on but the model runs on the CPU: not used");
    return;
  }
#ifdef OGR3MOT_WITH_CUDA
  graphs_ = std::make_unique<CudaGraphRunner>(model, log);
#endif
}

#ifdef OGR3MOT_WITH_CUDA
bool NmpClassifier::Runtime::replay(const TrackingGraph& graph, GraphScores& scores) {
  return graphs_ && graphs_->classify(graph, scores);
}

CudaGraphStats NmpClassifier::Runtime::stats() const {
  return graphs_ ? graphs_->stats() : CudaGraphStats{};
}
#else
// A CPU-only libtorch never has the model on CUDA: no CUDA graphs.
bool NmpClassifier::Runtime::replay(const TrackingGraph&, GraphScores&) {
  return false;
}

CudaGraphStats NmpClassifier::Runtime::stats() const {
  return {};
}
#endif

NmpClassifier::NmpClassifier(const std::string& model_path, ComputeDevice device,
                             std::size_t window_frames, bool use_velocity, LogSink& log,
                             NmpClassifierOptions options)
    : runtime_(std::make_unique<Runtime>(model_path, device, log, options)) {
  torch::jit::Module& module = runtime_->model.module();
  info_.feature_schema_version =
      static_cast<int>(attribute<std::int64_t>(module, model_path, "feature_schema_version"));
  info_.window_frames =
      static_cast<int>(attribute<std::int64_t>(module, model_path, "window_frames"));
  info_.iterations = static_cast<int>(attribute<std::int64_t>(module, model_path, "iterations"));
  info_.use_velocity = attribute<bool>(module, model_path, "use_velocity");
  // Models exported before the attribute existed were trained on one kind of detector.
  info_.velocity_optional = module.hasattr("velocity_optional") &&
                            attribute<bool>(module, model_path, "velocity_optional");
  const auto classes = attribute<c10::List<std::string>>(module, model_path, "classes");

  std::ostringstream problems;
  if (info_.feature_schema_version != kFeatureSchemaVersion) {
    problems << " feature schema " << info_.feature_schema_version << " (this build reads "
             << kFeatureSchemaVersion << ");";
  }
  if (static_cast<std::size_t>(info_.window_frames) != window_frames) {
    problems << " trained with T = " << info_.window_frames << ", configured T = " << window_frames
             << ";";
  }
  // A model trained with and without velocities also runs where they are off (zero features).
  const bool velocity_fits =
      info_.use_velocity == use_velocity || (info_.velocity_optional && !use_velocity);
  if (!velocity_fits) {
    problems << " trained " << (info_.use_velocity ? "with" : "without")
             << " velocity features, configured " << (use_velocity ? "with" : "without") << ";";
  }
  bool same_classes = classes.size() == kNumObjectClasses;
  for (std::size_t c = 0; same_classes && c < kNumObjectClasses; ++c) {
    same_classes = classes.get(c) == className(kAllObjectClasses[c]);
  }
  if (!same_classes) problems << " a different class list;";
  if (!problems.str().empty()) {
    throw ModelLoadError("model '" + model_path + "' does not fit this tracker:" + problems.str());
  }
  info_.weights_sha256 = checkWeights(module, model_path, log);
  runtime_->model.optimiseForInference();

  // TorchScript's first runs optimise the graph: warm up at load, not on the first frame. A model
  // whose forward takes other inputs fails here, at load, with the file's name.
  TrackingGraph empty;
  GraphScores scores;
  try {
    for (int k = 0; k < 2; ++k) classify(empty, scores);
  } catch (const std::exception& error) {
    throw ModelLoadError("model '" + model_path + "' fails on an empty graph: " + error.what());
  }
  runtime_->startCudaGraphs(options.cuda_graphs, log);
  log.log(LogLevel::kInfo, "loaded NMP model " + model_path + " (L = " +
                               std::to_string(info_.iterations) + ") on " + computeDevice());
}

NmpClassifier::~NmpClassifier() = default;

bool NmpClassifier::onCuda() const {
  return runtime_->model.onCuda();
}

std::string NmpClassifier::computeDevice() const {
  return runtime_->model.deviceDescription();
}

CudaGraphStats NmpClassifier::cudaGraphStats() const {
  return runtime_->stats();
}

std::vector<c10::IValue> NmpClassifier::Runtime::inputsOnCuda(const InputArrays& arrays) {
  const std::size_t total = stagedBytes(arrays);
  if (!host_staging_.defined() || static_cast<std::size_t>(host_staging_.numel()) < total) {
    const auto capacity = static_cast<std::int64_t>(std::max<std::size_t>(2 * total, 1 << 16));
    host_staging_ =
        torch::empty({capacity}, torch::TensorOptions().dtype(torch::kUInt8).pinned_memory(true));
    device_staging_ = torch::empty(
        {capacity}, torch::TensorOptions().dtype(torch::kUInt8).device(model.device()));
  }
  stage(arrays, host_staging_.data_ptr<std::uint8_t>());
  // Asynchronous on the current stream, so ordered before the forward; the host buffer is not
  // touched again until the scores have come back (a synchronising copy).
  device_staging_.narrow(0, 0, static_cast<std::int64_t>(total))
      .copy_(host_staging_.narrow(0, 0, static_cast<std::int64_t>(total)), /*non_blocking=*/true);
  return stagedInputs(arrays, device_staging_.data_ptr<std::uint8_t>(), model.device());
}

void NmpClassifier::classify(const TrackingGraph& graph, GraphScores& scores) {
  if (runtime_->replay(graph, scores)) return;
  const auto [detection, detection_edge, track_edge] =
      checkedOutputs(runtime_->model.forward(runtime_->inputs(graph)), scoredRows(graph));
  // One copy back (one synchronisation) for all three score vectors.
  const torch::Tensor all =
      torch::cat({detection, detection_edge, track_edge}).to(torch::kCPU, torch::kFloat32);
  const float* values = all.data_ptr<float>();
  scores.detection.assign(values, values + detection.numel());
  values += detection.numel();
  scores.detection_edge.assign(values, values + detection_edge.numel());
  values += detection_edge.numel();
  scores.track_edge.assign(values, values + track_edge.numel());
}

}  // namespace ogr3mot
