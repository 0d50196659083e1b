#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "ogr3mot/detection.h"

namespace ogr3mot {

// One frame as the graph sees it: validated detections plus where the ego was.
struct WindowFrame {
  std::int64_t sequence = 0;  // position in the tracker's input stream
  // Never reused within the process (0: no frame yet): caches of what is computed from a frame's
  // contents key on it, whichever window or tracker the frame came through.
  std::uint64_t uid = 0;
  double timestamp = 0.0;
  Eigen::Vector3d ego_position = Eigen::Vector3d::Zero();
  std::vector<Detection> detections;
};

// The last T frames (Sec. 3: "the detections of the last T frames"), slot 0 the oldest. A ring
// buffer whose frames keep their detection capacity, so pushing allocates nothing once warm.
class FrameWindow {
 public:
  explicit FrameWindow(std::size_t capacity);

  void push(std::int64_t sequence, const Frame& frame);
  void clear() { size_ = 0; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return frames_.size(); }
  bool empty() const { return size_ == 0; }
  const WindowFrame& at(std::size_t slot) const;
  const WindowFrame& newest() const { return at(size_ - 1); }
  std::optional<std::size_t> slotOf(std::int64_t sequence) const;
  const Detection& detection(std::int64_t sequence, std::int32_t index) const;

 private:
  std::vector<WindowFrame> frames_;
  std::size_t oldest_ = 0;
  std::size_t size_ = 0;
};

}  // namespace ogr3mot
