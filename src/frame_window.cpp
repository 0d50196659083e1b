#include "ogr3mot/frame_window.h"

#include <atomic>
#include <stdexcept>

namespace ogr3mot {

namespace {
std::atomic<std::uint64_t> next_frame_uid{1};
}  // namespace

FrameWindow::FrameWindow(std::size_t capacity) : frames_(capacity) {
  if (capacity == 0) throw std::invalid_argument("FrameWindow needs room for at least one frame");
}

void FrameWindow::push(std::int64_t sequence, const Frame& frame) {
  std::size_t target;
  if (size_ < frames_.size()) {
    target = (oldest_ + size_) % frames_.size();
    ++size_;
  } else {
    target = oldest_;
    oldest_ = (oldest_ + 1) % frames_.size();
  }
  WindowFrame& slot = frames_[target];
  slot.sequence = sequence;
  slot.uid = next_frame_uid.fetch_add(1, std::memory_order_relaxed);
  slot.timestamp = frame.timestamp;
  slot.ego_position = frame.ego_pose.translation();
  slot.detections.assign(frame.detections.begin(), frame.detections.end());
}

const WindowFrame& FrameWindow::at(std::size_t slot) const {
  if (slot >= size_) throw std::out_of_range("FrameWindow::at: no such slot");
  return frames_[(oldest_ + slot) % frames_.size()];
}

std::optional<std::size_t> FrameWindow::slotOf(std::int64_t sequence) const {
  for (std::size_t slot = 0; slot < size_; ++slot) {
    if (at(slot).sequence == sequence) return slot;
  }
  return std::nullopt;
}

const Detection& FrameWindow::detection(std::int64_t sequence, std::int32_t index) const {
  const std::optional<std::size_t> slot = slotOf(sequence);
  if (!slot) throw std::out_of_range("FrameWindow::detection: frame is no longer in the window");
  return at(*slot).detections.at(static_cast<std::size_t>(index));
}

}  // namespace ogr3mot
