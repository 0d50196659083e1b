#pragma once

#include <stdexcept>

namespace ogr3mot {

// A model file that is missing, unreadable, not TorchScript or not an NMP model of this tracker.
class ModelLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A model whose forward returned something other than the three score vectors of the graph.
class ModelOutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ogr3mot
