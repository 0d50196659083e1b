// A vehicle runs the tracker for hours: on a steady stream the heap stops growing once the
// buffers have reached their working size (they keep their capacity frame to frame, and the
// graph builder's frame indices are bounded by the window).
#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ogr3mot/heuristic_classifier.h"
#include "ogr3mot/tracker.h"
#include "test_helpers.h"

using namespace ogr3mot;

namespace {

class SilentSink : public LogSink {
 public:
  void log(LogLevel, const std::string&) override {}
};

// Bytes the process holds from malloc (every allocator path ends there: new, Eigen, PCL, FLANN).
std::size_t heapInUse() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

// 80 cars and pedestrians crossing a 200 m square and wrapping around at its edges (so tracks end
// and new ones start forever), detected with noise, 10 % misses and 8 false positives per frame.
class SteadyStream {
 public:
  Frame next() {
    const double t = 0.1 * frame_++;
    std::vector<Detection> detections;
    for (int k = 0; k < 80; ++k) {
      const ObjectClass object_class = k % 4 == 0 ? ObjectClass::kPedestrian : ObjectClass::kCar;
      const double speed = object_class == ObjectClass::kCar ? 8.0 + k % 5 : 1.3;
      const double x = std::fmod(7.0 * k + speed * t, 200.0);
      const double y = 2.5 * k;
      if (uniform_(rng_) < 0.1) continue;
      detections.push_back(test::makeDetection(x + noise_(rng_), y + noise_(rng_), object_class,
                                               0.5 + 0.5 * uniform_(rng_), k));
    }
    for (int k = 0; k < 8; ++k) {
      detections.push_back(test::makeDetection(200.0 * uniform_(rng_), 200.0 * uniform_(rng_),
                                               ObjectClass::kCar, 0.3 * uniform_(rng_)));
    }
    return test::makeFrame(t, detections);
  }

 private:
  int frame_ = 0;
  std::mt19937 rng_{7};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> noise_{0.0, 0.1};
};

}  // namespace

TEST(TrackerMemory, SteadyStreamStopsGrowingTheHeapOnceWarm) {
  SilentSink sink;
  TrackerConfig config;
  Tracker tracker(config,
                  std::make_unique<HeuristicClassifier>(config.graph, HeuristicClassifierConfig{}),
                  sink);
  SteadyStream stream;
  // Buffers grow towards the largest graph and the longest-lived track seen; on this stream the
  // heap levels off after about 5,000 frames (about 830 kB).
  for (int frame = 0; frame < 6000; ++frame) tracker.step(stream.next());
  const std::size_t warm = heapInUse();
  std::size_t peak = warm;
  for (int frame = 0; frame < 10000; ++frame) {
    tracker.step(stream.next());
    peak = std::max(peak, heapInUse());
  }
  EXPECT_GT(tracker.tracks().size(), 40u);  // the stream keeps tracks alive...
  std::uint32_t newest_id = 0;
  for (const Track& track : tracker.tracks()) newest_id = std::max(newest_id, track.id);
  EXPECT_GT(newest_id, 200u);  // ...and ends and starts them
  // A leak of one small block per frame would add ten times this over 10,000 frames.
  EXPECT_LT(peak, warm + 32 * 1024) << "heap in use after warm-up " << warm << " B, peak " << peak;
}
