#pragma once

// The NMP model's eight inputs over a graph's arrays, the staging layout that sends them to a GPU
// in one copy, and the check of its three outputs (internal to the libtorch boundary:
// NmpClassifier and CudaGraphRunner).
#include <torch/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

// One model input as (data, element count, columns, dtype).
struct InputArray {
  const void* data;
  std::size_t elements;
  std::int64_t columns;  // 0: a vector
  torch::ScalarType type;
  std::size_t bytes() const {
    return elements * (type == torch::kFloat32 ? sizeof(float) : sizeof(std::int64_t));
  }
};

using InputArrays = std::array<InputArray, 8>;

// The graph's model inputs in the order of the model's forward arguments (kModelInputNames).
InputArrays inputArrays(const TrackingGraph& graph);

// The inputs as tensors over the graph's own memory (the model only reads them).
std::vector<c10::IValue> inputsInPlace(const InputArrays& arrays, const torch::Device& device);

// The staging layout: the arrays one after another, each at a 256-byte aligned offset (aligned
// device views for vector loads). stagedBytes() is its size, stage() writes the arrays into it,
// stagedInputs() views a copy of it (on any device) as the model's inputs.
std::size_t stagedBytes(const InputArrays& arrays);
void stage(const InputArrays& arrays, std::uint8_t* buffer);
std::vector<c10::IValue> stagedInputs(const InputArrays& arrays, std::uint8_t* buffer,
                                      const torch::Device& device);

// The three score vectors of a forward: a tuple of three float tensors with `rows` scores (one
// per detection, detection edge and track edge of the inputs); throws ModelOutputError otherwise.
std::array<torch::Tensor, 3> checkedOutputs(const c10::IValue& output,
                                            const std::array<std::size_t, 3>& rows);

// Those rows of a graph's inputs.
std::array<std::size_t, 3> scoredRows(const TrackingGraph& graph);

}  // namespace ogr3mot
