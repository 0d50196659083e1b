#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "ogr3mot/box.h"
#include "ogr3mot/object_class.h"
#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

struct BoxAtFrame {
  std::int64_t frame_sequence = 0;
  Box3D box;
};

// Everything the tracker keeps about one track besides its Kalman filter: bookkeeping for
// termination and output, the posterior boxes that become its track nodes in the graph, and the
// ground-truth objects of its matched detections (for the oracle and for training labels).
struct TrackRecord {
  std::uint32_t id = 0;
  ObjectClass object_class = ObjectClass::kCar;
  double birth_time = 0.0;
  double last_update_time = 0.0;
  std::uint32_t hits = 0;
  // Born from one detection below the updater's confirm_threshold: tracked, not yet reported.
  bool tentative = false;
  double detection_score_sum = 0.0;   // sum of matched detection scores (tracking_score)
  double classifier_score_sum = 0.0;  // sum of the classifier's node probabilities of them
  // Posterior boxes at earlier frames still in the window, oldest first (at most T-1).
  std::vector<BoxAtFrame> history;
  // The Kalman prediction at the newest frame: the newest track node.
  Box3D predicted;
  // Its matched detections in frames still in the window (the MPN baseline's track).
  std::vector<DetectionRef> matched;
  // (ground-truth id, matched detections with that id).
  std::vector<std::pair<std::int64_t, std::uint32_t>> gt_votes;

  // The ground-truth object of most of the matched detections; -1 when none had one. Ties go to
  // the object seen first.
  std::int64_t gtIdentity() const;
  void addGtVote(std::int64_t gt_id);
};

}  // namespace ogr3mot
