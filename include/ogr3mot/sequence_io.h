#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "ogr3mot/detection.h"

namespace ogr3mot {

// A ground-truth box of a sequence file (for evaluation and bird's-eye views; the tracker never
// reads it).
struct GroundTruthBox {
  std::string instance;
  Box3D box;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  ObjectClass object_class = ObjectClass::kCar;
};

struct SequenceFrame {
  std::string sample_token;
  Frame frame;  // detections carry gt_instance_id = index into Sequence::instances
  std::vector<GroundTruthBox> ground_truth;
};

// One scene of the project's sequence format (docs/data_format.md).
struct Sequence {
  std::string scene;
  std::string detector;
  bool detector_has_velocity = false;
  std::vector<SequenceFrame> frames;
  // Ground-truth instance names; a detection's gt_instance_id indexes this list.
  std::vector<std::string> instances;
};

// A sequence file that cannot be used; the message names the file and the record.
class SequenceFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kSequenceFormatVersion = 1;

Sequence readSequence(const std::string& path);
void writeSequence(const Sequence& sequence, const std::string& path);

}  // namespace ogr3mot
