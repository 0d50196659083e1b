#pragma once

#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "ogr3mot/track.h"

namespace ogr3mot {

class TrackingResultsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a nuScenes tracking submission (ours or another tracker's) into tracks per sample token.
// Track ids: the number after the last '_' of tracking_id where it is one ("<scene>_<id>", as
// TrackingResultsWriter writes), else a number given to each distinct tracking_id.
std::unordered_map<std::string, std::vector<Track>> readTrackingResults(const std::string& path);

}  // namespace ogr3mot
