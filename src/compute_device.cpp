#include "ogr3mot/compute_device.h"

#include <stdexcept>

namespace ogr3mot {

ComputeDevice computeDeviceFromName(const std::string& name) {
  if (name == "cpu") return ComputeDevice::kCpu;
  if (name == "cuda") return ComputeDevice::kCuda;
  throw std::invalid_argument("unknown compute device '" + name + "' (expected 'cpu' or 'cuda')");
}

}  // namespace ogr3mot
