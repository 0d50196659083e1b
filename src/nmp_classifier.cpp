#include "ogr3mot/nmp_classifier.h"

#include <sstream>

#include "ogr3mot/object_class.h"

namespace ogr3mot {

namespace {

torch::Tensor floats(const std::vector<float>& values, int dim) {
  // from_blob does not copy; the model only reads its inputs.
  return torch::from_blob(const_cast<float*>(values.data()),
                          {static_cast<std::int64_t>(values.size() / dim), dim}, torch::kFloat32);
}

torch::Tensor indices(const std::vector<std::int64_t>& values) {
  return torch::from_blob(const_cast<std::int64_t*>(values.data()),
                          {static_cast<std::int64_t>(values.size())}, torch::kInt64);
}

void copyScores(const torch::Tensor& probabilities, std::vector<float>& out) {
  const torch::Tensor cpu = probabilities.to(torch::kCPU, torch::kFloat32).contiguous();
  out.assign(cpu.data_ptr<float>(), cpu.data_ptr<float>() + cpu.numel());
}

template <typename T>
T attribute(torch::jit::Module& module, const std::string& path, const char* name) {
  if (!module.hasattr(name)) {
    throw ModelLoadError("model '" + path + "' has no '" + name +
                         "' attribute: not a model exported by scripts/train.py");
  }
  return module.attr(name).to<T>();
}

}  // namespace

NmpClassifier::NmpClassifier(const std::string& model_path, ComputeDevice device,
                             std::size_t window_frames, bool use_velocity, LogSink& log)
    : model_(std::make_unique<TorchModel>(model_path, device, log)) {
  torch::jit::Module& module = model_->module();
  info_.feature_schema_version =
      static_cast<int>(attribute<std::int64_t>(module, model_path, "feature_schema_version"));
  info_.window_frames = static_cast<int>(attribute<std::int64_t>(module, model_path, "window_frames"));
  info_.iterations = static_cast<int>(attribute<std::int64_t>(module, model_path, "iterations"));
  info_.use_velocity = attribute<bool>(module, model_path, "use_velocity");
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
  if (info_.use_velocity != use_velocity) {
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

  // TorchScript's first runs optimise the graph: warm up at load, not on the first frame.
  TrackingGraph empty;
  GraphScores scores;
  for (int k = 0; k < 2; ++k) classify(empty, scores);
  log.log(LogLevel::kInfo, "loaded NMP model " + model_path + " (L = " +
                               std::to_string(info_.iterations) + ") on " +
                               model_->deviceDescription());
}

void NmpClassifier::classify(const TrackingGraph& graph, GraphScores& scores) {
  const torch::Device& device = model_->device();
  std::vector<c10::IValue> inputs = {
      floats(graph.detection_features, kDetectionFeatureDim).to(device),
      floats(graph.track_features, kTrackFeatureDim).to(device),
      floats(graph.detection_edge_features, kDetectionEdgeFeatureDim).to(device),
      floats(graph.track_edge_features, kTrackEdgeFeatureDim).to(device),
      indices(graph.detection_edge_source).to(device),
      indices(graph.detection_edge_target).to(device),
      indices(graph.track_edge_track_node).to(device),
      indices(graph.track_edge_detection).to(device),
  };
  const auto outputs = model_->forward(std::move(inputs)).toTuple();
  copyScores(outputs->elements()[0].toTensor(), scores.detection);
  copyScores(outputs->elements()[1].toTensor(), scores.detection_edge);
  copyScores(outputs->elements()[2].toTensor(), scores.track_edge);
}

}  // namespace ogr3mot
