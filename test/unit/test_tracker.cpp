// The online loop: initialisation over two steps, greedy order by age, termination, Kalman
// update, the time rules and bad input (Sec. 3.2; docs/reliability.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "ogr3mot/oracle_classifier.h"
#include "ogr3mot/tracker.h"
#include "test_helpers.h"

using namespace ogr3mot;
using test::makeDetection;
using test::makeFrame;

namespace {

class SilentSink : public LogSink {
 public:
  void log(LogLevel level, const std::string& message) override {
    if (level == LogLevel::kWarn) warnings.push_back(message);
  }
  std::vector<std::string> warnings;
};

// Every node and edge active: only the updater's own rules decide.
class AllActiveClassifier : public Classifier {
 public:
  using Classifier::classify;
  void classify(const TrackingGraph& graph, GraphScores& scores) override {
    scores.detection.assign(graph.numDetections(), 1.0F);
    scores.detection_edge.assign(graph.numDetectionEdges(), 1.0F);
    scores.track_edge.assign(graph.numTrackEdges(), 1.0F);
  }
};

TrackerConfig config2Hz() {
  TrackerConfig config;
  config.updater.max_time_since_update = 1.5;
  config.graph.use_velocity = false;  // the test detections carry no velocity
  return config;
}

Detection car(double x, double y, std::int64_t gt, double score = 0.8) {
  return makeDetection(x, y, ObjectClass::kCar, score, gt);
}

}  // namespace

TEST(Tracker, InitialisationTakesTwoStepsAndEstimatesVelocityFromThePositions) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1)}));
  EXPECT_TRUE(tracker.tracks().empty());  // step one: only a preliminary track
  ASSERT_EQ(tracker.updater().preliminary().size(), 1u);

  tracker.step(makeFrame(0.5, {car(1.0, 0.5, 1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const Track& track = tracker.tracks()[0];
  EXPECT_EQ(track.id, 1u);
  EXPECT_EQ(track.hits, 2u);
  EXPECT_DOUBLE_EQ(track.age, 0.5);
  EXPECT_DOUBLE_EQ(track.box.center.x(), 1.0);
  EXPECT_DOUBLE_EQ(track.velocity.x(), 2.0);
  EXPECT_DOUBLE_EQ(track.velocity.y(), 1.0);
  EXPECT_NEAR(track.tracking_score, 0.8, 1e-12);
  EXPECT_TRUE(tracker.updater().preliminary().empty());
}

TEST(Tracker, PreliminaryDetectionsAreReportedUnderTheIdTheirTrackTakes) {
  SilentSink sink;
  TrackerConfig config = config2Hz();
  config.updater.output_preliminary = true;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  // Object 1 and a false detection (no ground truth: the oracle makes it inactive).
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1, 0.7), car(20.0, 0.0, -1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // the preliminary detection of object 1 only
  const Track first = tracker.tracks()[0];
  EXPECT_EQ(first.hits, 1u);
  EXPECT_DOUBLE_EQ(first.box.center.x(), 0.0);
  EXPECT_NEAR(first.tracking_score, 0.7, 1e-12);
  EXPECT_FALSE(first.confirmed);

  tracker.step(makeFrame(0.5, {car(1.0, 0.5, 1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, first.id);  // confirmed under the same id
  EXPECT_EQ(tracker.tracks()[0].hits, 2u);
  EXPECT_TRUE(tracker.tracks()[0].confirmed);

  // A preliminary that is never confirmed burns its id: the next object gets a new one.
  tracker.step(makeFrame(1.0, {car(1.5, 0.75, 1), car(40.0, 0.0, 2)}));
  tracker.step(makeFrame(1.5, {car(2.0, 1.0, 1)}));
  tracker.step(makeFrame(2.0, {car(2.5, 1.25, 1), car(60.0, 0.0, 3)}));
  std::set<std::uint32_t> ids;
  for (const Track& track : tracker.tracks()) ids.insert(track.id);
  EXPECT_EQ(ids.size(), tracker.tracks().size());
  EXPECT_EQ(tracker.tracks().size(), 2u);  // object 1's track and object 3's preliminary
  EXPECT_EQ(*ids.rbegin(), first.id + 2);  // object 2's id (first.id + 1) is not reused
}

TEST(Tracker, PreliminaryDetectionsAreNotReportedByDefault) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1)}));
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.step(makeFrame(0.5, {car(1.0, 0.5, 1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, 1u);
}

// Node probability 0.6 for every detection, every edge active.
class NodeProbabilityClassifier : public AllActiveClassifier {
 public:
  using Classifier::classify;
  void classify(const TrackingGraph& graph, GraphScores& scores) override {
    AllActiveClassifier::classify(graph, scores);
    scores.detection.assign(graph.numDetections(), 0.6F);
  }
};

TEST(Tracker, TrackScoreIsTheMeanDetectorScoreTheClassifierProbabilityOrTheirGeometricMean) {
  for (const auto& [kind, expected] :
       {std::pair{TrackScore::kDetection, 0.8}, std::pair{TrackScore::kClassifier, 0.6},
        std::pair{TrackScore::kGeometric, std::sqrt(0.8 * 0.6)}}) {
    TrackerConfig config = config2Hz();
    config.updater.track_score = kind;
    SilentSink sink;
    Tracker tracker(config, std::make_unique<NodeProbabilityClassifier>(), sink);
    for (int k = 0; k < 4; ++k) tracker.step(makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1)}));
    ASSERT_EQ(tracker.tracks().size(), 1u);
    EXPECT_EQ(tracker.tracks()[0].hits, 4u);
    EXPECT_NEAR(tracker.tracks()[0].tracking_score, expected, 1e-6);
  }
}

// A broken model: NaN node scores, edge scores above 1.
class BrokenClassifier : public Classifier {
 public:
  using Classifier::classify;
  void classify(const TrackingGraph& graph, GraphScores& scores) override {
    scores.detection.assign(graph.numDetections(), std::numeric_limits<float>::quiet_NaN());
    scores.detection_edge.assign(graph.numDetectionEdges(), 2.0F);
    scores.track_edge.assign(graph.numTrackEdges(), -std::numeric_limits<float>::infinity());
  }
};

TEST(Tracker, ScoresThatAreNotProbabilitiesCountAsInactiveAndAreCounted) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<BrokenClassifier>(), sink);
  for (int k = 0; k < 4; ++k) tracker.step(makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1)}));
  EXPECT_TRUE(tracker.tracks().empty());  // NaN nodes never start a track
  EXPECT_GE(tracker.counters().invalid_scores,
            4u + 3u);  // 4 frames' nodes, 3 detection edges at least
  for (const float score : tracker.lastScores().detection_edge) EXPECT_EQ(score, 0.0F);
}

TEST(Tracker, ABirthThresholdBelowOneStartsConfidentDetectionsAtOnce) {
  TrackerConfig config = config2Hz();
  config.updater.birth_threshold = 0.9F;  // the oracle gives real detections probability 1
  SilentSink sink;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1), makeDetection(30, 0)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // no preliminary step for the real car
  EXPECT_EQ(tracker.tracks()[0].hits, 1u);
  EXPECT_DOUBLE_EQ(tracker.tracks()[0].velocity.x(), 0.0);  // nothing to estimate it from yet
  EXPECT_TRUE(tracker.updater().preliminary().empty());
  tracker.step(makeFrame(0.5, {car(1.0, 0.0, 1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].hits, 2u);
  EXPECT_EQ(tracker.tracks()[0].id, 1u);
}

// classes.<c>.birth_threshold: one class born at once, the others keep the two steps.
TEST(Tracker, APerClassBirthThresholdStartsOnlyThatClassAtOnce) {
  TrackerConfig config = config2Hz();
  config.updater.class_birth_threshold[classIndex(ObjectClass::kPedestrian)] = 0.9F;
  SilentSink sink;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(
      0.0, {car(0.0, 0.0, 1), makeDetection(20.0, 0.0, ObjectClass::kPedestrian, 0.8, 2)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // the pedestrian at once
  EXPECT_EQ(tracker.tracks()[0].object_class, ObjectClass::kPedestrian);
  ASSERT_EQ(tracker.updater().preliminary().size(), 1u);  // the car waits for its second step
  tracker.step(makeFrame(
      0.5, {car(1.0, 0.0, 1), makeDetection(20.5, 0.0, ObjectClass::kPedestrian, 0.8, 2)}));
  EXPECT_EQ(tracker.tracks().size(), 2u);
}

// classes.<c>.node_threshold: every node at 0.6 is inactive under the common 0.7, so only the
// class with its own lower threshold starts tracks (in two steps), and its tracks keep updating.
TEST(Tracker, APerClassNodeThresholdLetsOnlyThatClassStartTracks) {
  TrackerConfig config = config2Hz();
  config.updater.node_threshold = 0.7F;
  config.updater.class_node_threshold[classIndex(ObjectClass::kPedestrian)] = 0.5F;
  SilentSink sink;
  Tracker tracker(config, std::make_unique<NodeProbabilityClassifier>(), sink);
  for (int k = 0; k < 3; ++k) {
    tracker.step(
        makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1),
                            makeDetection(20.0 + 0.5 * k, 0.0, ObjectClass::kPedestrian, 0.8, 2)}));
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].object_class, ObjectClass::kPedestrian);
  EXPECT_EQ(tracker.tracks()[0].hits, 3u);
}

// updater.confirm_threshold: a single-detection birth below it is tracked at once but reported
// only when a second detection joins it; one that never gets one is never reported.
TEST(Tracker, TentativeBirthsAreReportedOnlyOnceASecondDetectionConfirmsThem) {
  TrackerConfig config = config2Hz();
  config.updater.birth_threshold = 0.5F;    // the classifier gives every node 0.6: births at once
  config.updater.confirm_threshold = 0.7F;  // and all of them tentative
  SilentSink sink;
  Tracker tracker(config, std::make_unique<NodeProbabilityClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1), car(0.0, 40.0, 2)}));
  EXPECT_TRUE(tracker.tracks().empty());  // nothing reported yet
  ASSERT_EQ(tracker.updater().tracks().size(), 2u);
  EXPECT_TRUE(tracker.updater().preliminary().empty());  // born, not preliminary

  tracker.step(makeFrame(0.5, {car(1.0, 0.0, 1)}));  // the second object is not seen again
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].hits, 2u);
  const std::uint32_t confirmed_id = tracker.tracks()[0].id;
  for (int k = 2; k < 6; ++k) tracker.step(makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // the unconfirmed one ended without a report
  EXPECT_EQ(tracker.tracks()[0].id, confirmed_id);
  EXPECT_EQ(tracker.updater().tracks().size(), 1u);

  config.updater.confirm_threshold = 0.5F;  // below the births' probability: reported at once
  Tracker reporting(config, std::make_unique<NodeProbabilityClassifier>(), sink);
  reporting.step(makeFrame(0.0, {car(0.0, 0.0, 1), car(0.0, 40.0, 2)}));
  EXPECT_EQ(reporting.tracks().size(), 2u);
}

// report_tentative: the same tentative births are reported at once, with their score and
// confirmed false, and the same id turns confirmed when a second detection joins it; the tracks
// are those of births reported without a confirmation threshold.
TEST(Tracker, ReportedTentativeBirthsAreFlaggedUnconfirmedUntilASecondDetection) {
  TrackerConfig config = config2Hz();
  config.updater.birth_threshold = 0.5F;
  config.updater.confirm_threshold = 0.7F;
  config.report_tentative = true;
  SilentSink sink;
  Tracker tentative(config, std::make_unique<NodeProbabilityClassifier>(), sink);
  config.updater.confirm_threshold = 0.0F;
  config.report_tentative = false;
  Tracker at_once(config, std::make_unique<NodeProbabilityClassifier>(), sink);
  const std::vector<Frame> frames = {makeFrame(0.0, {car(0.0, 0.0, 1), car(0.0, 40.0, 2)}),
                                     makeFrame(0.5, {car(1.0, 0.0, 1)}),
                                     makeFrame(1.0, {car(2.0, 0.0, 1)})};
  for (std::size_t k = 0; k < frames.size(); ++k) {
    tentative.step(frames[k]);
    at_once.step(frames[k]);
    ASSERT_EQ(tentative.tracks().size(), at_once.tracks().size()) << "frame " << k;
    for (std::size_t i = 0; i < tentative.tracks().size(); ++i) {
      const Track& track = tentative.tracks()[i];
      EXPECT_EQ(track.id, at_once.tracks()[i].id);
      EXPECT_EQ(track.box.center, at_once.tracks()[i].box.center);
      EXPECT_EQ(track.tracking_score, at_once.tracks()[i].tracking_score);
      EXPECT_EQ(track.confirmed, track.hits >= 2) << "frame " << k << ", track " << track.id;
      EXPECT_TRUE(at_once.tracks()[i].confirmed);
    }
  }
  EXPECT_EQ(tentative.tracks().size(), 1u);  // the second object was never seen again
}

// budget.max_tracks: a clutter storm cannot grow the track set without bound; births beyond it
// are refused, counted and warned about once, and the tracks already held keep being updated.
TEST(Tracker, BirthsBeyondMaxTracksAreRefusedCountedAndTheHeldTracksGoOn) {
  TrackerConfig config = config2Hz();
  config.updater.birth_threshold = 0.9F;
  config.updater.max_tracks = 2;
  SilentSink sink;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1), car(0.0, 20.0, 2)}));
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_EQ(tracker.counters().births_over_budget, 0u);
  for (int k = 1; k <= 2; ++k) {
    tracker.step(makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1), car(1.0 * k, 20.0, 2),
                                     car(0.0, 40.0, 3 + k), car(0.0, 60.0, 5 + k)}));
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_EQ(tracker.counters().births_over_budget, 4u);  // two refused per frame
  for (const Track& track : tracker.tracks()) {
    EXPECT_LE(track.id, 2u);    // the first two, still held
    EXPECT_EQ(track.hits, 3u);  // and matched in every frame
  }
  ASSERT_EQ(sink.warnings.size(), 1u);  // once, not per frame
  EXPECT_NE(sink.warnings[0].find("budget.max_tracks (2)"), std::string::npos) << sink.warnings[0];
}

TEST(Tracker, UnconfirmedPreliminariesAndInactiveDetectionsMakeNoTrack) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1), makeDetection(30, 0)}));  // 2nd: false positive
  EXPECT_EQ(tracker.updater().preliminary().size(), 1u);  // inactive node is not preliminary
  tracker.step(makeFrame(0.5, {car(50.0, 0.0, 2)}));      // not joined: preliminary dropped
  EXPECT_TRUE(tracker.tracks().empty());
  ASSERT_EQ(tracker.updater().preliminary().size(), 1u);
  EXPECT_EQ(tracker.updater().preliminary()[0].frame_sequence, 1);
}

TEST(Tracker, ConfirmedTrackIsUpdatedThroughAlgorithmOne) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  for (int k = 0; k < 6; ++k) {
    tracker.step(makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1), car(20.0, 1.0 * k, 2)}));
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  for (const Track& track : tracker.tracks()) {
    EXPECT_EQ(track.hits, 6u);
    EXPECT_DOUBLE_EQ(track.time_since_update, 0.0);
  }
  const auto& assignments = tracker.updater().lastAssignments();
  ASSERT_EQ(assignments.size(), 2u);
  EXPECT_EQ(assignments[0].nodes.size(), 3u);  // one detection in each of the T = 3 frames
  EXPECT_EQ(assignments[0].quality, 3);
  EXPECT_NEAR(tracker.tracks()[0].velocity.x(), 2.0, 0.2);
}

TEST(Tracker, NaiveMatchingUsesOnlyTheNewestFramesTrackEdges) {
  TrackerConfig config = config2Hz();
  config.updater.matching = Matching::kNaive;
  SilentSink sink;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  for (int k = 0; k < 6; ++k) {
    tracker.step(makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1), car(20.0, 1.0 * k, 2)}));
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  for (const TrackAssignment& assignment : tracker.updater().lastAssignments()) {
    ASSERT_EQ(assignment.nodes.size(), 1u);  // Algorithm 1 took all three frames (test above)
    EXPECT_TRUE(assignment.updated);
    EXPECT_EQ(assignment.quality, 0);
  }
  for (const Track& track : tracker.tracks()) EXPECT_EQ(track.hits, 6u);
}

TEST(Tracker, MpnBaselineTracksThroughDetectionEdgesWithoutTrackNodes) {
  TrackerConfig config = config2Hz();
  config.updater.matching = Matching::kDetectionEdges;
  SilentSink sink;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  for (int k = 0; k < 6; ++k) {
    tracker.step(makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1), car(1.0 * k + 3.0, 0.0, 2)}));
    EXPECT_EQ(tracker.lastGraph().numTrackNodes(), 0u);
    EXPECT_EQ(tracker.lastGraph().numTrackEdges(), 0u);
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  for (const Track& track : tracker.tracks()) EXPECT_EQ(track.hits, 6u);
  for (const TrackAssignment& assignment : tracker.updater().lastAssignments()) {
    EXPECT_TRUE(assignment.updated);
    EXPECT_EQ(assignment.quality,
              2);  // active edges to the track's detections of both earlier frames
  }
  // Each track kept its own object (the two cars are 3 m apart, closer than the edge gate).
  for (const TrackRecord& record : tracker.updater().tracks())
    EXPECT_EQ(record.gt_votes.size(), 1u);
}

TEST(Tracker, OlderTracksChooseFirst) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<AllActiveClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1)}));
  tracker.step(makeFrame(0.5, {car(0.0, 0.0, 1)}));  // track 1 born at t = 0
  tracker.step(makeFrame(1.0, {car(0.0, 0.0, 1), car(0.0, 3.0, 2)}));
  tracker.step(makeFrame(1.5, {car(0.0, 0.0, 1), car(0.0, 3.0, 2)}));  // track 2 born at t = 1
  ASSERT_EQ(tracker.updater().tracks().size(), 2u);
  // One detection halfway between them: both have active track edges to it; the older takes it.
  tracker.step(makeFrame(2.0, {car(0.0, 1.5, 1)}));
  const auto& assignments = tracker.updater().lastAssignments();
  ASSERT_EQ(assignments.size(), 2u);
  EXPECT_EQ(assignments[0].track_id, 1u);
  EXPECT_TRUE(assignments[0].updated);
  EXPECT_EQ(assignments[1].track_id, 2u);
  EXPECT_FALSE(assignments[1].updated);
}

TEST(Tracker, TrackEndsAfterMaxTimeSinceUpdateAndCoastsUntilThen) {
  SilentSink sink;
  TrackerConfig config = config2Hz();
  config.output_coasting_tracks = true;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1)}));
  tracker.step(makeFrame(0.5, {car(1.0, 0.0, 1)}));
  for (const double t : {1.0, 1.5}) {
    tracker.step(makeFrame(t, {}));
    ASSERT_EQ(tracker.tracks().size(), 1u) << t;
    EXPECT_GT(tracker.tracks()[0].time_since_update, 0.0);
    EXPECT_LT(tracker.tracks()[0].tracking_score, 0.8);  // coasting lowers the score
  }
  EXPECT_NEAR(tracker.tracks()[0].box.center.x(), 3.0, 1e-9);  // predicted at 2 m/s
  tracker.step(makeFrame(2.0, {}));  // 1.5 s without an update: three missed steps at 2 Hz
  EXPECT_TRUE(tracker.tracks().empty());
  EXPECT_TRUE(tracker.updater().tracks().empty());
  EXPECT_EQ(tracker.updater().lastTerminated(), 1u);
}

TEST(Tracker, HeldBackOutputsAreScaledWhileUpdatedTracksKeepTheirScore) {
  SilentSink sink;
  TrackerConfig config = config2Hz();
  config.output_coasting_tracks = true;
  config.updater.output_preliminary = true;
  config.held_back_score_scale = 0.01;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1, 0.7)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // the preliminary detection
  EXPECT_NEAR(tracker.tracks()[0].tracking_score, 0.007, 1e-12);
  tracker.step(makeFrame(0.5, {car(1.0, 0.0, 1, 0.9)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // confirmed and updated: the mean detector score
  EXPECT_NEAR(tracker.tracks()[0].tracking_score, 0.8, 1e-12);
  tracker.step(makeFrame(1.0, {}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // coasting: a third of its life gone, then scaled
  EXPECT_NEAR(tracker.tracks()[0].tracking_score, 0.8 * (1.0 - 0.5 / 1.5) * 0.01, 1e-12);
}

TEST(Tracker, CoastingTracksAreHiddenUnlessAskedFor) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1)}));
  tracker.step(makeFrame(0.5, {car(1.0, 0.0, 1)}));
  tracker.step(makeFrame(1.0, {}));
  EXPECT_TRUE(tracker.tracks().empty());
  EXPECT_EQ(tracker.updater().tracks().size(), 1u);
}

TEST(Tracker, DuplicateOrSlightlyOlderFramesAreRejectedAndCounted) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(10.0, {car(0.0, 0.0, 1)}));
  tracker.step(makeFrame(10.5, {car(1.0, 0.0, 1)}));
  EXPECT_EQ(tracker.step(makeFrame(10.5, {car(1.0, 0.0, 1)})), FrameOutcome::kRejectedOutOfOrder);
  EXPECT_EQ(tracker.step(makeFrame(9.6, {})), FrameOutcome::kRejectedOutOfOrder);
  EXPECT_EQ(tracker.counters().frames_rejected_out_of_order, 2u);
  EXPECT_EQ(tracker.tracks().size(), 1u);  // nothing already tracked was lost
  EXPECT_EQ(sink.warnings.size(), 2u);
}

TEST(Tracker, JumpBackBeyondThresholdResetsWithAWarning) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(10.0, {car(0.0, 0.0, 1)}));
  tracker.step(makeFrame(10.5, {car(1.0, 0.0, 1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.step(makeFrame(9.4, {car(5.0, 0.0, 1)})), FrameOutcome::kTrackedAfterReset);
  EXPECT_TRUE(tracker.tracks().empty());
  EXPECT_EQ(tracker.counters().resets, 1u);
  ASSERT_EQ(sink.warnings.size(), 1u);
  EXPECT_NE(sink.warnings[0].find("resetting"), std::string::npos);
  tracker.step(makeFrame(9.9, {car(6.0, 0.0, 1)}));  // tracking resumes on the new timeline
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, 2u);  // a new id: ids are never reused after a reset
}

TEST(Tracker, BadDetectionsAreDroppedAndCountedWhileTheRestIsTracked) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  Detection nan_car = car(std::numeric_limits<double>::quiet_NaN(), 0.0, 2);
  Detection flat_car = car(5.0, 5.0, 3);
  flat_car.box.height = 0.0;
  Detection bad_score = car(9.0, 9.0, 4, 7.5);
  Detection far_car = car(1e6, 0.0, 5);
  Detection huge_car = car(20.0, 0.0, 6);
  huge_car.box.length = 1e308;
  Detection fast_car = car(30.0, 0.0, 7);
  fast_car.has_velocity = true;
  fast_car.velocity.x() = 1e5;
  tracker.step(makeFrame(
      0.0, {car(0.0, 0.0, 1), nan_car, flat_car, bad_score, far_car, huge_car, fast_car}));
  tracker.step(makeFrame(0.5, {nan_car, car(1.0, 0.0, 1)}));
  tracker.step(makeFrame(1.0, {}));  // an empty frame is a valid frame
  tracker.step(makeFrame(1.5, {car(3.0, 0.0, 1)}));
  EXPECT_EQ(tracker.counters().detections.count(RejectReason::kNonFinite), 2u);
  EXPECT_EQ(tracker.counters().detections.count(RejectReason::kNonPositiveSize), 1u);
  EXPECT_EQ(tracker.counters().detections.count(RejectReason::kScoreOutOfRange), 1u);
  EXPECT_EQ(tracker.counters().detections.count(RejectReason::kOutOfBounds), 3u);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].hits, 3u);
  EXPECT_EQ(tracker.counters().frames_tracked, 4u);
}

TEST(Tracker, DetectionsWithoutVelocityUnderAVelocityConfigAreTrackedCountedAndWarnedOnce) {
  SilentSink sink;
  TrackerConfig config = config2Hz();
  config.graph.use_velocity = true;
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  Detection with_velocity = car(20.0, 5.0, 2);
  with_velocity.has_velocity = true;
  for (int k = 0; k < 3; ++k) {
    with_velocity.box.center.x() = 20.0 + 0.5 * k;
    tracker.step(makeFrame(0.5 * k, {car(1.0 * k, 0.0, 1), with_velocity}));
  }
  EXPECT_EQ(tracker.counters().detections_without_velocity, 3u);
  ASSERT_EQ(sink.warnings.size(), 1u);
  EXPECT_NE(sink.warnings[0].find("without velocity"), std::string::npos);
  EXPECT_EQ(tracker.tracks().size(), 2u);  // both objects are tracked all the same
  // A config without velocity expects none: nothing counted.
  SilentSink quiet;
  Tracker plain(config2Hz(), std::make_unique<OracleClassifier>(), quiet);
  plain.step(makeFrame(0.0, {car(0.0, 0.0, 1)}));
  EXPECT_EQ(plain.counters().detections_without_velocity, 0u);
  EXPECT_TRUE(quiet.warnings.empty());
}

// Every node and edge at one probability.
class ConstantClassifier : public Classifier {
 public:
  explicit ConstantClassifier(float probability) : probability_(probability) {}
  using Classifier::classify;
  void classify(const TrackingGraph& graph, GraphScores& scores) override {
    scores.detection.assign(graph.numDetections(), probability_);
    scores.detection_edge.assign(graph.numDetectionEdges(), probability_);
    scores.track_edge.assign(graph.numTrackEdges(), probability_);
  }

 private:
  float probability_;
};

TEST(Tracker, RetuningAppliesFromTheNextFrameAndRefusesValuesOutsideTheConfigRanges) {
  SilentSink sink;
  TrackerConfig config = config2Hz();
  config.updater.node_threshold = 0.5F;
  config.validator.min_score = 0.1;
  Tracker tracker(config, std::make_unique<ConstantClassifier>(0.6F), sink);
  EXPECT_FLOAT_EQ(tracker.liveTuning().node_threshold, 0.5F);
  EXPECT_DOUBLE_EQ(tracker.liveTuning().min_score, 0.1);
  tracker.step(makeFrame(0.0, {car(0.0, 0.0, 1)}));
  tracker.step(makeFrame(0.5, {car(1.0, 0.0, 1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // 0.6 >= 0.5: a track

  LiveTuning strict = tracker.liveTuning();
  strict.node_threshold = 0.7F;
  strict.edge_threshold = 0.55F;  // the running track's edges (0.6) stay active
  tracker.retune(strict);
  EXPECT_FLOAT_EQ(tracker.liveTuning().edge_threshold, 0.55F);
  tracker.step(makeFrame(1.0, {car(2.0, 0.0, 1), car(20.0, 0.0, 2)}));
  tracker.step(makeFrame(1.5, {car(3.0, 0.0, 1), car(21.0, 0.0, 2)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);  // 0.6 < 0.7: the new object starts no track
  EXPECT_EQ(tracker.tracks()[0].id, 1u);

  LiveTuning above = strict;
  above.node_threshold = 1.5F;
  EXPECT_THROW(tracker.retune(above), std::invalid_argument);
  LiveTuning too_short = strict;
  too_short.max_time_since_update = 0.0;
  EXPECT_THROW(tracker.retune(too_short), std::invalid_argument);
  EXPECT_FLOAT_EQ(tracker.liveTuning().node_threshold, 0.7F);  // unchanged by a refusal
}

TEST(Tracker, StageTimesAreAccumulatedPerFrame) {
  SilentSink sink;
  Tracker tracker(config2Hz(), std::make_unique<OracleClassifier>(), sink);
  for (int k = 0; k < 4; ++k) tracker.step(makeFrame(0.5 * k, {car(k, 0.0, 1)}));
  EXPECT_EQ(tracker.stageTimes().frames, 4u);
  EXPECT_GT(tracker.stageTimes().graph_build + tracker.stageTimes().update, 0.0);
}

TEST(DuplicateSuppressor, DropsTheLowerScoredCrossClassTwinOnly) {
  DuplicateSuppressor suppressor({true, 1.0});
  std::vector<Detection> detections = {
      makeDetection(0.0, 0.0, ObjectClass::kTruck, 0.9),
      makeDetection(0.3, 0.2, ObjectClass::kBus, 0.5),    // twin of the truck: dropped
      makeDetection(0.4, 0.0, ObjectClass::kTruck, 0.4),  // same class: kept
      makeDetection(5.0, 0.0, ObjectClass::kCar, 0.3),
      makeDetection(5.0, 1.5, ObjectClass::kPedestrian, 0.8),  // 1.5 m away: kept
  };
  RejectionCounter counter;
  EXPECT_EQ(suppressor.suppress(detections, counter), 1u);
  ASSERT_EQ(detections.size(), 4u);
  EXPECT_EQ(detections[0].object_class, ObjectClass::kTruck);
  EXPECT_EQ(detections[1].object_class, ObjectClass::kTruck);
  EXPECT_EQ(counter.count(RejectReason::kCrossClassDuplicate), 1u);

  DuplicateSuppressor off({false, 1.0});
  std::vector<Detection> twins = {makeDetection(0, 0, ObjectClass::kTruck, 0.9),
                                  makeDetection(0, 0, ObjectClass::kBus, 0.5)};
  EXPECT_EQ(off.suppress(twins, counter), 0u);
  EXPECT_EQ(twins.size(), 2u);
}
