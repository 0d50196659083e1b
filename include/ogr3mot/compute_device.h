#pragma once

#include <string>

namespace ogr3mot {

enum class ComputeDevice { kCpu, kCuda };

// Parses "cpu" / "cuda"; throws std::invalid_argument naming the accepted values otherwise.
ComputeDevice computeDeviceFromName(const std::string& name);

}  // namespace ogr3mot
