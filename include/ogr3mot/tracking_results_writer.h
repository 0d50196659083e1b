#pragma once

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "ogr3mot/track.h"

namespace ogr3mot {

// Streams a nuScenes tracking submission ({"meta": ..., "results": {sample_token: [box, ...]}})
// sample by sample, so thousands of samples never sit in one JSON tree. Every sample handed in is
// written, also when it has no tracks; at most max_boxes_per_sample (the devkit's limit: 500)
// boxes per sample, the highest tracking scores first.
class TrackingResultsWriter {
 public:
  explicit TrackingResultsWriter(const std::string& path, std::size_t max_boxes_per_sample = 500);
  ~TrackingResultsWriter();
  TrackingResultsWriter(const TrackingResultsWriter&) = delete;
  TrackingResultsWriter& operator=(const TrackingResultsWriter&) = delete;

  // tracking_id is "<scene>_<track id>", unique over the whole submission. A sample token given
  // twice (two scenes claiming one sample) is a std::runtime_error: the devkit would take either.
  void addSample(const std::string& sample_token, const std::string& scene,
                 const std::vector<Track>& tracks);
  // Ends the file; a failed write (a full disk) is a std::runtime_error.
  void close();

  std::size_t samplesWritten() const { return samples_; }
  std::size_t boxesDropped() const { return dropped_; }

 private:
  bool finish() noexcept;  // ends and closes the file once; false when writing failed

  std::string path_;
  std::ofstream out_;
  std::size_t max_boxes_;
  std::size_t samples_ = 0;
  std::size_t dropped_ = 0;
  std::set<std::string> tokens_;
  bool closed_ = false;
};

}  // namespace ogr3mot
