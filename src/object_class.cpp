#include "ogr3mot/object_class.h"

namespace ogr3mot {

namespace {
constexpr std::array<std::string_view, kNumObjectClasses> kClassNames = {
    "bicycle", "bus", "car", "motorcycle", "pedestrian", "trailer", "truck",
};
}  // namespace

void writeOneHot(ObjectClass object_class, float* out) {
  for (std::size_t c = 0; c < kNumObjectClasses; ++c) {
    out[c] = c == classIndex(object_class) ? 1.0F : 0.0F;
  }
}

std::string_view className(ObjectClass object_class) {
  return kClassNames.at(classIndex(object_class));
}

std::optional<ObjectClass> classFromName(std::string_view name) {
  for (const ObjectClass object_class : kAllObjectClasses) {
    if (kClassNames[classIndex(object_class)] == name) {
      return object_class;
    }
  }
  return std::nullopt;
}

std::optional<ObjectClass> classFromKittiType(std::string_view kitti_type) {
  if (kitti_type == "Car") return ObjectClass::kCar;
  if (kitti_type == "Pedestrian") return ObjectClass::kPedestrian;
  if (kitti_type == "Cyclist") return ObjectClass::kBicycle;
  return std::nullopt;
}

}  // namespace ogr3mot
