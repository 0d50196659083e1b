#pragma once

#include <torch/script.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "ogr3mot/log_sink.h"

namespace ogr3mot {

enum class ComputeDevice { kCpu, kCuda };

// Parses "cpu" / "cuda"; throws std::invalid_argument naming the accepted values otherwise.
ComputeDevice computeDeviceFromName(const std::string& name);

// A model file that is missing, unreadable, not TorchScript or not an NMP model of this tracker.
class ModelLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A model whose forward returned something other than the three score vectors of the graph.
class ModelOutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Owns one TorchScript module in eval mode on one device. Asking for CUDA where no GPU (or no CUDA
// libtorch) exists falls back to the CPU with a warning, so a vehicle without a GPU keeps tracking.
class TorchModel {
 public:
  TorchModel(const std::string& path, ComputeDevice requested, LogSink& log);

  // Runs forward() without autograd; inputs must already be on device().
  c10::IValue forward(std::vector<c10::IValue> inputs);

  const torch::Device& device() const { return device_; }
  bool onCuda() const { return device_.is_cuda(); }
  // "cpu" or "cuda:0 (<GPU name>)", for logs and diagnostics.
  std::string deviceDescription() const;
  torch::jit::Module& module() { return module_; }
  const std::string& path() const { return path_; }

  // True when this libtorch was built with CUDA and a GPU is visible.
  static bool cudaAvailable();

 private:
  std::string path_;
  torch::Device device_;
  torch::jit::Module module_;
};

}  // namespace ogr3mot
