#include "ogr3mot/nmp_classifier.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <map>
#include <sstream>

#include "ogr3mot/object_class.h"
#include "ogr3mot/torch_model.h"

namespace ogr3mot {

namespace {

// The model's eight inputs as (data, element count, columns, dtype), in its argument order.
struct InputArray {
  const void* data;
  std::size_t elements;
  std::int64_t columns;  // 0: a vector
  torch::ScalarType type;
  std::size_t bytes() const {
    return elements * (type == torch::kFloat32 ? sizeof(float) : sizeof(std::int64_t));
  }
};

std::array<InputArray, 8> inputArrays(const TrackingGraph& g) {
  return {{{g.detection_features.data(), g.detection_features.size(), kDetectionFeatureDim,
            torch::kFloat32},
           {g.track_features.data(), g.track_features.size(), kTrackFeatureDim, torch::kFloat32},
           {g.detection_edge_features.data(), g.detection_edge_features.size(),
            kDetectionEdgeFeatureDim, torch::kFloat32},
           {g.track_edge_features.data(), g.track_edge_features.size(), kTrackEdgeFeatureDim,
            torch::kFloat32},
           {g.detection_edge_source.data(), g.detection_edge_source.size(), 0, torch::kInt64},
           {g.detection_edge_target.data(), g.detection_edge_target.size(), 0, torch::kInt64},
           {g.track_edge_track_node.data(), g.track_edge_track_node.size(), 0, torch::kInt64},
           {g.track_edge_detection.data(), g.track_edge_detection.size(), 0, torch::kInt64}}};
}

// A tensor over memory owned elsewhere (the graph or a staging buffer); the model only reads it.
torch::Tensor view(void* data, const InputArray& array, const torch::Device& device) {
  const auto options = torch::TensorOptions().dtype(array.type).device(device);
  if (array.columns == 0)
    return torch::from_blob(data, {static_cast<std::int64_t>(array.elements)}, options);
  return torch::from_blob(
      data, {static_cast<std::int64_t>(array.elements) / array.columns, array.columns}, options);
}

constexpr std::size_t kAlignment = 256;  // keeps every device view aligned for vector loads

std::size_t aligned(std::size_t bytes) {
  return (bytes + kAlignment - 1) / kAlignment * kAlignment;
}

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

// The three score vectors of a forward, checked against the graph: a tuple of three float
// tensors, one score per detection, detection edge and track edge.
std::array<torch::Tensor, 3> checkedOutputs(const c10::IValue& output, const TrackingGraph& graph) {
  const auto fail = [](const std::string& problem) -> std::array<torch::Tensor, 3> {
    throw ModelOutputError("the NMP model's output " + problem);
  };
  if (!output.isTuple()) return fail("is a " + output.tagKind() + ", not a tuple of 3 tensors");
  const auto& elements = output.toTupleRef().elements();
  if (elements.size() != 3)
    return fail("has " + std::to_string(elements.size()) + " elements, not 3");
  // Counted from the model's inputs (the rows it was given), not the graph's bookkeeping.
  const std::array<std::size_t, 3> expected = {
      graph.detection_features.size() / kDetectionFeatureDim, graph.detection_edge_source.size(),
      graph.track_edge_detection.size()};
  std::array<torch::Tensor, 3> tensors;
  for (std::size_t k = 0; k < 3; ++k) {
    if (!elements[k].isTensor()) return fail("element " + std::to_string(k) + " is not a tensor");
    tensors[k] = elements[k].toTensor();
    if (static_cast<std::size_t>(tensors[k].numel()) != expected[k]) {
      return fail("element " + std::to_string(k) + " has " + std::to_string(tensors[k].numel()) +
                  " scores for " + std::to_string(expected[k]) + " graph elements");
    }
  }
  return tensors;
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
  Runtime(const std::string& model_path, ComputeDevice device, LogSink& log, int cpu_threads)
      : model(model_path, device, log, cpu_threads) {}

  // The model's inputs over the graph's arrays (CPU) or over one staged copy of them (CUDA).
  std::vector<c10::IValue> inputs(const TrackingGraph& graph) {
    return model.onCuda() ? inputsOnCuda(graph) : inputsOnCpu(graph);
  }

  TorchModel model;

 private:
  std::vector<c10::IValue> inputsOnCpu(const TrackingGraph& graph) const;
  std::vector<c10::IValue> inputsOnCuda(const TrackingGraph& graph);

  torch::Tensor host_staging_;    // pinned, bytes
  torch::Tensor device_staging_;  // on the model's GPU, bytes
};

NmpClassifier::NmpClassifier(const std::string& model_path, ComputeDevice device,
                             std::size_t window_frames, bool use_velocity, LogSink& log,
                             int cpu_threads)
    : runtime_(std::make_unique<Runtime>(model_path, device, log, cpu_threads)) {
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

std::vector<c10::IValue> NmpClassifier::Runtime::inputsOnCpu(const TrackingGraph& graph) const {
  std::vector<c10::IValue> inputs;
  for (const InputArray& array : inputArrays(graph)) {
    inputs.emplace_back(view(const_cast<void*>(array.data), array, model.device()));
  }
  return inputs;
}

std::vector<c10::IValue> NmpClassifier::Runtime::inputsOnCuda(const TrackingGraph& graph) {
  const std::array<InputArray, 8> arrays = inputArrays(graph);
  std::size_t total = 0;
  for (const InputArray& array : arrays) total += aligned(array.bytes());
  if (!host_staging_.defined() || static_cast<std::size_t>(host_staging_.numel()) < total) {
    const auto capacity = static_cast<std::int64_t>(std::max<std::size_t>(2 * total, 1 << 16));
    host_staging_ =
        torch::empty({capacity}, torch::TensorOptions().dtype(torch::kUInt8).pinned_memory(true));
    device_staging_ = torch::empty(
        {capacity}, torch::TensorOptions().dtype(torch::kUInt8).device(model.device()));
  }
  auto* host = host_staging_.data_ptr<std::uint8_t>();
  std::size_t offset = 0;
  for (const InputArray& array : arrays) {
    if (array.bytes() > 0) std::memcpy(host + offset, array.data, array.bytes());
    offset += aligned(array.bytes());
  }
  // Asynchronous on the current stream, so ordered before the forward; the host buffer is not
  // touched again until the scores have come back (a synchronising copy).
  device_staging_.narrow(0, 0, static_cast<std::int64_t>(total))
      .copy_(host_staging_.narrow(0, 0, static_cast<std::int64_t>(total)), /*non_blocking=*/true);
  std::vector<c10::IValue> inputs;
  auto* device = device_staging_.data_ptr<std::uint8_t>();
  offset = 0;
  for (const InputArray& array : arrays) {
    inputs.emplace_back(view(device + offset, array, model.device()));
    offset += aligned(array.bytes());
  }
  return inputs;
}

void NmpClassifier::classify(const TrackingGraph& graph, GraphScores& scores) {
  const auto [detection, detection_edge, track_edge] =
      checkedOutputs(runtime_->model.forward(runtime_->inputs(graph)), graph);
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
