#pragma once

#include <string>

namespace ogr3mot {

enum class ComputeDevice { kCpu, kCuda };

// The matrix products on CUDA: fp32, or TF32 tensor cores (inputs rounded to a 10-bit mantissa,
// fp32 accumulation: faster, scores differ by about 1e-3). No effect on the CPU.
enum class CudaPrecision { kFp32, kTf32 };

// Parses "cpu" / "cuda"; throws std::invalid_argument naming the accepted values otherwise.
ComputeDevice computeDeviceFromName(const std::string& name);

}  // namespace ogr3mot
