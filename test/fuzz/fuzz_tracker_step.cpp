// libFuzzer harness: any bytes as a stream of frames (timestamps that may go backwards, jump or
// be NaN; detections with any coordinates, sizes, yaws, scores, velocities and classes) through
// the tracker with the heuristic and the oracle classifier. Tracker::step must never throw, every
// frame must be counted once, and the reported tracks must have unique ids and finite boxes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <set>

#include "ogr3mot/classifier_factory.h"
#include "ogr3mot/log_sink.h"
#include "ogr3mot/pipeline_config.h"
#include "ogr3mot/tracker.h"

namespace {

// Reads the input front to back; past its end every value is zero.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return offset_ >= size_; }
  std::uint8_t byte() { return offset_ < size_ ? data_[offset_++] : 0; }
  float number() {
    std::uint8_t raw[4] = {byte(), byte(), byte(), byte()};
    float value;
    std::memcpy(&value, raw, sizeof(value));
    return value;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

class NullSink : public ogr3mot::LogSink {
 public:
  void log(ogr3mot::LogLevel, const std::string&) override {}
};

ogr3mot::Frame nextFrame(Bytes& bytes, double& time) {
  ogr3mot::Frame frame;
  const std::uint8_t step = bytes.byte();
  // Mostly ordinary 0.1 s steps; sometimes any float (backwards, huge, NaN).
  time += step < 200 ? 0.1 : static_cast<double>(bytes.number());
  frame.timestamp = time;
  frame.ego_pose.translation() << bytes.number(), bytes.number(), 0.0;
  const int detections = bytes.byte() % 24;
  for (int k = 0; k < detections && !bytes.empty(); ++k) {
    ogr3mot::Detection d;
    // A small byte places a detection near a grid point, so tracks and edges form; a large one
    // takes raw floats.
    const std::uint8_t mode = bytes.byte();
    if (mode < 192) {
      d.box.center << (mode % 16) * 3.0 + 0.01 * bytes.byte(), (mode / 16) * 3.0, 0.5;
      d.box.width = 1.8;
      d.box.length = 4.2;
      d.box.height = 1.5;
      d.box.yaw = 0.01 * bytes.byte();
      d.score = bytes.byte() / 255.0;
    } else {
      d.box.center << bytes.number(), bytes.number(), bytes.number();
      d.box.width = bytes.number();
      d.box.length = bytes.number();
      d.box.height = bytes.number();
      d.box.yaw = bytes.number();
      d.score = bytes.number();
    }
    d.has_velocity = (mode & 1) != 0;
    d.velocity << bytes.number(), bytes.number();
    d.object_class = static_cast<ogr3mot::ObjectClass>(bytes.byte() % ogr3mot::kNumObjectClasses);
    if (bytes.byte() % 2) d.gt_instance_id = bytes.byte() % 8;  // the oracle's labels
    frame.detections.push_back(d);
  }
  return frame;
}

bool finite(const ogr3mot::Box3D& box) {
  return box.center.allFinite() && std::isfinite(box.width) && std::isfinite(box.length) &&
         std::isfinite(box.height) && std::isfinite(box.yaw);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static NullSink sink;
  Bytes bytes(data, size);
  ogr3mot::PipelineConfig config;
  config.classifier = bytes.byte() % 2 ? "oracle" : "heuristic";
  config.tracker.graph.use_velocity = bytes.byte() % 2;
  ogr3mot::Tracker tracker(config.tracker, ogr3mot::makeClassifier(config), sink);
  double time = 0.0;
  std::uint64_t frames = 0;
  while (!bytes.empty() && frames < 64) {
    tracker.step(nextFrame(bytes, time));
    ++frames;
    std::set<std::uint32_t> ids;
    for (const ogr3mot::Track& track : tracker.tracks()) {
      if (!ids.insert(track.id).second || !finite(track.box) ||
          !std::isfinite(track.tracking_score)) {
        __builtin_trap();
      }
    }
  }
  const ogr3mot::TrackerCounters& counters = tracker.counters();
  if (counters.frames_tracked + counters.frames_rejected_out_of_order != frames) __builtin_trap();
  return 0;
}
