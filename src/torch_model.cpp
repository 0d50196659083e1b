#include "ogr3mot/torch_model.h"

#include <ATen/Parallel.h>
#include <dlfcn.h>
#include <torch/csrc/jit/passes/tensorexpr_fuser.h>
#include <torch/cuda.h>

#include <fstream>
#include <utility>

#ifdef OGR3MOT_WITH_CUDA
#include <ATen/cuda/CUDAContext.h>
#endif

namespace ogr3mot {

bool TorchModel::cudaAvailable() {
  return torch::cuda::is_available();
}

namespace {

torch::Device chooseDevice(ComputeDevice requested, LogSink& log) {
  if (requested == ComputeDevice::kCpu) return torch::Device(torch::kCPU);
  if (TorchModel::cudaAvailable()) return torch::Device(torch::kCUDA, 0);
  log.log(LogLevel::kWarn,
          "CUDA was requested but is not available (no GPU, or a CPU-only libtorch); "
          "running the model on the CPU");
  return torch::Device(torch::kCPU);
}

torch::jit::Module loadModule(const std::string& path, const torch::Device& device) {
  if (!std::ifstream(path).good()) {
    throw ModelLoadError("model file '" + path + "' does not exist or cannot be read");
  }
  try {
    torch::jit::Module module = torch::jit::load(path, device);
    module.eval();
    return module;
  } catch (const c10::Error& error) {
    throw ModelLoadError("model file '" + path + "' is not a loadable TorchScript module: " +
                         error.what_without_backtrace());
  }
}

// OpenBLAS left at its default (one thread per core) under libtorch's own threads spins up
// threads for every small matrix product of a graph (measured: 53.6 -> 4.2 ms per synthetic frame
// with one BLAS thread), so it gets exactly the classifier's threads. Found at run time, so any
// BLAS (or none) links.
void setCpuThreads(int threads) {
  at::set_num_threads(threads);
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(threads);
}

}  // namespace

TorchModel::TorchModel(const std::string& path, ComputeDevice requested, LogSink& log,
                       int cpu_threads)
    : path_(path), device_(chooseDevice(requested, log)), module_(loadModule(path, device_)) {
  // TorchScript's kernel fuser specialises on tensor shapes, and every frame's graph has other
  // sizes: it would recompile in the loop (latency spikes), and on torch 2.11 with CUDA it failed
  // outright on the NMP network (a dtype error). Process-wide, and the unfused graph is fast.
  torch::jit::setTensorExprFuserEnabled(false);
  // Denormal floats (weights decayed towards zero, small activations) make CPU matrix products
  // an order of magnitude slower (measured: 42 -> 4.3 ms per synthetic graph); flushing them to
  // zero changes no score beyond 1e-30.
  at::globalContext().setFlushDenormal(true);
  if (!device_.is_cuda()) setCpuThreads(cpu_threads);
}

void TorchModel::optimiseForInference() {
  if (device_.is_cuda()) return;  // the GPU path is measured on its own (docs/benchmarks.md)
  try {
    torch::jit::Module frozen = torch::jit::freeze(module_);
    module_ = torch::jit::optimize_for_inference(frozen);
  } catch (const c10::Error& error) {
    throw ModelLoadError("model file '" + path_ +
                         "' cannot be optimised for inference: " + error.what_without_backtrace());
  }
}

c10::IValue TorchModel::forward(std::vector<c10::IValue> inputs) {
  const torch::NoGradGuard no_grad;
  return module_.forward(std::move(inputs));
}

std::string TorchModel::deviceDescription() const {
  if (!device_.is_cuda()) return "cpu";
#ifdef OGR3MOT_WITH_CUDA
  const cudaDeviceProp* properties = at::cuda::getDeviceProperties(device_.index());
  return device_.str() + " (" + properties->name + ")";
#else
  return device_.str();
#endif
}

}  // namespace ogr3mot
