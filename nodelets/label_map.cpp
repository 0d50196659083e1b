#include "label_map.h"

#include <ros/package.h>
#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace ogr3mot::ros {

LabelMap LabelMap::fromFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& error) {
    throw std::runtime_error("label map '" + path + "': " + error.what());
  }
  const YAML::Node labels = root["labels"];
  if (!labels || !labels.IsMap()) {
    throw std::runtime_error("label map '" + path +
                             "': needs a 'labels' map (detector label: class)");
  }
  LabelMap map;
  for (const auto& entry : labels) {
    if (!entry.first.IsScalar() || !entry.second.IsScalar()) {
      throw std::runtime_error("label map '" + path + "': every entry must be 'label: class'");
    }
    const std::string label = entry.first.Scalar();
    const std::string target = entry.second.Scalar();
    std::optional<ObjectClass> object_class;
    if (target != "ignore") {
      object_class = classFromName(target);
      if (!object_class) {
        throw std::runtime_error("label map '" + path + "': label '" + label + "' maps to '" +
                                 target + "', not a class (car, pedestrian, ...) or 'ignore'");
      }
    }
    if (!map.labels_.emplace(label, object_class).second) {
      throw std::runtime_error("label map '" + path + "': label '" + label + "' is given twice");
    }
  }
  return map;
}

LabelMap LabelMap::fromParameter(const ::ros::NodeHandle& pnh, const std::string& shipped) {
  std::string path;
  pnh.param<std::string>("label_map", path, ::ros::package::getPath("ogr3mot") + "/" + shipped);
  return fromFile(path);
}

LabelMap::Entry LabelMap::lookup(const std::string& label) const {
  const auto found = labels_.find(label);
  if (found == labels_.end()) return {Kind::kUnmapped, ObjectClass::kCar};
  if (!found->second) return {Kind::kIgnored, ObjectClass::kCar};
  return {Kind::kClass, *found->second};
}

}  // namespace ogr3mot::ros
