#include "model_io.h"

#include <cstring>
#include <string>

#include "ogr3mot/model_errors.h"

namespace ogr3mot {

namespace {

torch::Tensor view(void* data, const InputArray& array, const torch::Device& device) {
  const auto options = torch::TensorOptions().dtype(array.type).device(device);
  if (array.columns == 0)
    return torch::from_blob(data, {static_cast<std::int64_t>(array.elements)}, options);
  return torch::from_blob(
      data, {static_cast<std::int64_t>(array.elements) / array.columns, array.columns}, options);
}

constexpr std::size_t kAlignment = 256;

std::size_t aligned(std::size_t bytes) {
  return (bytes + kAlignment - 1) / kAlignment * kAlignment;
}

}  // namespace

InputArrays inputArrays(const TrackingGraph& g) {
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

std::vector<c10::IValue> inputsInPlace(const InputArrays& arrays, const torch::Device& device) {
  std::vector<c10::IValue> inputs;
  for (const InputArray& array : arrays)
    inputs.emplace_back(view(const_cast<void*>(array.data), array, device));
  return inputs;
}

std::size_t stagedBytes(const InputArrays& arrays) {
  std::size_t total = 0;
  for (const InputArray& array : arrays) total += aligned(array.bytes());
  return total;
}

void stage(const InputArrays& arrays, std::uint8_t* buffer) {
  for (const InputArray& array : arrays) {
    if (array.bytes() > 0) std::memcpy(buffer, array.data, array.bytes());
    buffer += aligned(array.bytes());
  }
}

std::vector<c10::IValue> stagedInputs(const InputArrays& arrays, std::uint8_t* buffer,
                                      const torch::Device& device) {
  std::vector<c10::IValue> inputs;
  for (const InputArray& array : arrays) {
    inputs.emplace_back(view(buffer, array, device));
    buffer += aligned(array.bytes());
  }
  return inputs;
}

std::array<std::size_t, 3> scoredRows(const TrackingGraph& graph) {
  return {graph.detection_features.size() / kDetectionFeatureDim,
          graph.detection_edge_source.size(), graph.track_edge_detection.size()};
}

std::array<torch::Tensor, 3> checkedOutputs(const c10::IValue& output,
                                            const std::array<std::size_t, 3>& rows) {
  const auto fail = [](const std::string& problem) -> std::array<torch::Tensor, 3> {
    throw ModelOutputError("the NMP model's output " + problem);
  };
  if (!output.isTuple()) return fail("is a " + output.tagKind() + ", not a tuple of 3 tensors");
  const auto& elements = output.toTupleRef().elements();
  if (elements.size() != 3)
    return fail("has " + std::to_string(elements.size()) + " elements, not 3");
  std::array<torch::Tensor, 3> tensors;
  for (std::size_t k = 0; k < 3; ++k) {
    if (!elements[k].isTensor()) return fail("element " + std::to_string(k) + " is not a tensor");
    tensors[k] = elements[k].toTensor();
    if (static_cast<std::size_t>(tensors[k].numel()) != rows[k]) {
      return fail("element " + std::to_string(k) + " has " + std::to_string(tensors[k].numel()) +
                  " scores for " + std::to_string(rows[k]) + " graph elements");
    }
  }
  return tensors;
}

}  // namespace ogr3mot
