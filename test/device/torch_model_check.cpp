// Loads one TorchScript model on CUDA and on the CPU through ogr3mot::TorchModel and compares the
// outputs; prints the device it ran on. Exit status 0 only when CUDA was used and outputs agree.
#include <iostream>

#include "ogr3mot/torch_model.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: torch_model_check MODEL.pt\n";
    return 2;
  }
  ogr3mot::StderrLogSink log(ogr3mot::LogLevel::kInfo);
  ogr3mot::TorchModel gpu(argv[1], ogr3mot::ComputeDevice::kCuda, log);
  ogr3mot::TorchModel cpu(argv[1], ogr3mot::ComputeDevice::kCpu, log);
  std::cout << "cuda available: " << ogr3mot::TorchModel::cudaAvailable()
            << ", model device: " << gpu.deviceDescription() << "\n";
  torch::manual_seed(3);
  const torch::Tensor values = torch::randn({5000, 4});
  const torch::Tensor segment = torch::randint(0, 300, {5000}, torch::kLong);
  const torch::Tensor on_cpu = cpu.forward({values, segment, int64_t{300}}).toTensor();
  const torch::Tensor on_gpu =
      gpu.forward({values.to(gpu.device()), segment.to(gpu.device()), int64_t{300}})
          .toTensor()
          .cpu();
  const double max_difference = (on_cpu - on_gpu).abs().max().item<double>();
  std::cout << "max |cpu - cuda| = " << max_difference << "\n";
  return gpu.onCuda() && max_difference < 1e-4 ? 0 : 1;
}
