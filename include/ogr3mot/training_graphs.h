#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "ogr3mot/classifier.h"
#include "ogr3mot/pipeline_config.h"
#include "ogr3mot/sequence_io.h"
#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

// The paper's four augmentations (Sec. 3.3 "Data augmentation"), all seeded.
struct AugmentationConfig {
  double drop_detection = 0.0;   // probability that a detection is removed (missed detections)
  double position_noise = 0.0;   // m, standard deviation of noise on detection x and y
  double end_object = 0.0;       // probability that an object's detections stop at a random time
                                 // (all detections of a track removed: termination)
  double drop_track = 0.0;       // probability that a track is left out of a graph while its
                                 // detections stay (initialisation)
  double drop_all_tracks = 0.0;  // probability that a graph loses every track (as at a sequence
                                 // start: many true detections without a track edge)
  std::uint32_t seed = 0;
};

// A graph as the tracker built it, with the ground-truth labels of Sec. 3.3: a detection is
// active when it belongs to an object, a detection edge when both ends are the same object, a
// track edge when the detection is the track's object.
struct LabelledGraph {
  TrackingGraph graph;
  GraphScores labels;
};

// Makes training graphs with the deployment code: the real Tracker runs over a sequence, driven
// by `driver` (the oracle for stage one: tracks built from ground-truth associations through the
// Kalman filter; a trained model for stage two: the tracks the model makes itself), and every
// graph it builds is kept with labels from the ground truth.
class TrainingGraphGenerator {
 public:
  TrainingGraphGenerator(PipelineConfig config, AugmentationConfig augmentation);

  // driver == nullptr: the oracle drives (stage one).
  std::vector<LabelledGraph> generate(const Sequence& sequence, Classifier* driver = nullptr);

 private:
  Frame augmentedFrame(const SequenceFrame& frame, const std::vector<double>& end_time);
  void dropTracks(LabelledGraph& sample);

  PipelineConfig config_;
  AugmentationConfig augmentation_;
  std::mt19937 rng_;
};

// Removes one track's nodes and edges from a graph and its labels (the index arrays are
// renumbered). Exposed for tests.
void removeTrack(LabelledGraph& sample, std::size_t track);

}  // namespace ogr3mot
