#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace ogr3mot {

// The seven nuScenes tracking classes. The numeric value is the index of the class in one-hot
// features and in per-class config arrays, so the order is part of the feature schema.
enum class ObjectClass : std::uint8_t {
  kBicycle = 0,
  kBus = 1,
  kCar = 2,
  kMotorcycle = 3,
  kPedestrian = 4,
  kTrailer = 5,
  kTruck = 6,
};

inline constexpr std::size_t kNumObjectClasses = 7;

inline constexpr std::array<ObjectClass, kNumObjectClasses> kAllObjectClasses = {
    ObjectClass::kBicycle,    ObjectClass::kBus,     ObjectClass::kCar,   ObjectClass::kMotorcycle,
    ObjectClass::kPedestrian, ObjectClass::kTrailer, ObjectClass::kTruck,
};

constexpr std::size_t classIndex(ObjectClass object_class) {
  return static_cast<std::size_t>(object_class);
}

// The class's one-hot feature (kNumObjectClasses floats, class order above) written to `out`.
void writeOneHot(ObjectClass object_class, float* out);

// nuScenes tracking name, e.g. "car".
std::string_view className(ObjectClass object_class);

// Inverse of className(); std::nullopt for anything that is not one of the seven names.
std::optional<ObjectClass> classFromName(std::string_view name);

// KITTI tracking types: Car -> car, Pedestrian -> pedestrian, Cyclist -> bicycle; all other KITTI
// types (Van, Truck, Tram, Misc, Person, DontCare) are not tracked and give std::nullopt.
std::optional<ObjectClass> classFromKittiType(std::string_view kitti_type);

}  // namespace ogr3mot
