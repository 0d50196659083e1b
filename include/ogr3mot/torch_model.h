#pragma once

#include <torch/script.h>

#include <string>
#include <vector>

#include "ogr3mot/compute_device.h"
#include "ogr3mot/log_sink.h"
#include "ogr3mot/model_errors.h"

namespace ogr3mot {

// Owns one TorchScript module in eval mode on one device. Asking for CUDA where no GPU (or no CUDA
// libtorch) exists falls back to the CPU with a warning, so a vehicle without a GPU keeps tracking.
class TorchModel {
 public:
  // On the CPU the model's products use `cpu_threads` threads (libtorch's intra-op pool and a
  // BLAS found at run time; both process-wide).
  TorchModel(const std::string& path, ComputeDevice requested, LogSink& log, int cpu_threads = 1);

  // On the CPU: folds the weights into the forward graph as constants, pre-transposed for the
  // matrix products (torch::jit::freeze + optimize_for_inference: 0.66x the time on KITTI graphs).
  // Call after reading attributes and parameters: the frozen module keeps neither.
  void optimiseForInference();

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
