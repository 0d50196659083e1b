#pragma once

#include <ros/ros.h>

#include <map>
#include <optional>
#include <string>

#include "messages.h"  // first: see messages.h
#include "ogr3mot/object_class.h"

namespace ogr3mot::ros {

// A detector's labels -> the tracker's classes, from a YAML file (config/labels/*.yaml):
//   labels:
//     "1": car
//     "4": ignore      # known to the detector, deliberately not tracked
// Labels are strings (numeric ids are written as their decimal text). fromFile() throws
// std::runtime_error naming the file and the entry when the file cannot be read, has no
// `labels` map, or maps a label to anything but one of the seven class names or `ignore`.
class LabelMap {
 public:
  enum class Kind { kClass, kIgnored, kUnmapped };
  struct Entry {
    Kind kind = Kind::kUnmapped;
    ObjectClass object_class = ObjectClass::kCar;  // meaningful for kClass only
  };

  static LabelMap fromFile(const std::string& path);
  // The file named by the private parameter ~label_map, by default the package's
  // `shipped` (a path relative to the ogr3mot package).
  static LabelMap fromParameter(const ::ros::NodeHandle& pnh, const std::string& shipped);

  Entry lookup(const std::string& label) const;
  std::size_t size() const { return labels_.size(); }

 private:
  std::map<std::string, std::optional<ObjectClass>> labels_;  // std::nullopt: ignored
};

}  // namespace ogr3mot::ros
