// Residual tracks: the detections no track took, linked frame to frame and reported below every
// real track (docs/benchmarks.md, thirteenth round).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "ogr3mot/oracle_classifier.h"
#include "ogr3mot/residual_tracks.h"
#include "ogr3mot/tracker.h"
#include "test_helpers.h"

using namespace ogr3mot;
using test::carAndPedestrianGates;
using test::makeDetection;
using test::makeFrame;
using test::NullSink;

namespace {

struct Ids {
  std::uint32_t next = 100;
  std::uint32_t operator()() { return next++; }
};

std::vector<Track> stepAll(ResidualTracks& residual, const std::vector<Detection>& detections,
                           double dt, Ids& ids) {
  std::vector<std::size_t> all(detections.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<double> scores;
  for (const Detection& detection : detections) scores.push_back(detection.score);
  std::vector<Track> out;
  residual.step(detections, all, scores, dt, std::ref(ids), out);
  return out;
}

}  // namespace

TEST(ResidualTracks, LinksTheNearestDetectionOfTheSameClassWithinTheDetectionEdgeGate) {
  ResidualTracks residual({true, 0.01}, carAndPedestrianGates());
  Ids ids;
  const auto first = stepAll(residual,
                             {makeDetection(0, 0, ObjectClass::kCar, 0.6),
                              makeDetection(0, 10, ObjectClass::kPedestrian, 0.5)},
                             0.0, ids);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].id, 100u);
  EXPECT_EQ(first[1].id, 101u);
  EXPECT_NEAR(first[0].tracking_score, 0.006, 1e-12);
  EXPECT_EQ(first[0].hits, 1u);

  // The car moved 3 m (within 4 m); a second car nearer to nothing; the pedestrian moved 2 m
  // (beyond 1.3 m): a new id. A car never takes a pedestrian's id.
  const auto second = stepAll(
      residual,
      {makeDetection(0, 10.5, ObjectClass::kCar, 0.9), makeDetection(3, 0, ObjectClass::kCar, 0.8),
       makeDetection(0, 12, ObjectClass::kPedestrian, 0.5)},
      0.1, ids);
  ASSERT_EQ(second.size(), 3u);
  EXPECT_EQ(second[0].id, 102u);
  EXPECT_EQ(second[1].id, 100u);
  EXPECT_EQ(second[1].hits, 2u);
  EXPECT_DOUBLE_EQ(second[1].age, 0.1);
  EXPECT_NEAR(second[1].tracking_score, 0.01 * (0.6 + 0.8) / 2.0, 1e-12);
  EXPECT_EQ(second[2].id, 103u);
}

TEST(ResidualTracks, NearestPairsLinkFirstAndEachResidualOnce) {
  ResidualTracks residual({true, 0.01}, carAndPedestrianGates());
  Ids ids;
  stepAll(residual, {makeDetection(0, 0), makeDetection(5, 0)}, 0.0, ids);  // ids 100, 101
  // Both new cars are within reach of both old ones; each takes the nearer free one.
  const auto next = stepAll(residual, {makeDetection(2, 0), makeDetection(4, 0)}, 0.1, ids);
  ASSERT_EQ(next.size(), 2u);
  EXPECT_EQ(next[0].id, 100u);
  EXPECT_EQ(next[1].id, 101u);
  // A frame without them ends both: the next detection at the same place gets a new id.
  stepAll(residual, {}, 0.1, ids);
  EXPECT_EQ(stepAll(residual, {makeDetection(4, 0)}, 0.1, ids)[0].id, 102u);
  residual.reset();
  EXPECT_EQ(stepAll(residual, {makeDetection(4, 0)}, 0.1, ids)[0].id, 103u);
}

TEST(Tracker, ResidualTracksReportTheDetectionsNoTrackTookWithoutChangingTheTracks) {
  NullSink sink;
  TrackerConfig config;
  config.graph.use_velocity = false;
  const auto run = [&](bool report) {
    config.residual = {report, 0.01};
    Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
    std::vector<std::vector<Track>> outputs;
    for (int k = 0; k < 4; ++k) {
      // Object 1 is tracked; a false detection (no ground truth: inactive for the oracle) drifts
      // by 1 m per frame.
      tracker.step(makeFrame(0.5 * k, {makeDetection(k, 0, ObjectClass::kCar, 0.9, 1),
                                       makeDetection(30 + k, 0, ObjectClass::kCar, 0.4)}));
      outputs.push_back(tracker.tracks());
    }
    return outputs;
  };
  const auto plain = run(false);
  const auto with_residual = run(true);
  std::set<std::uint32_t> track_ids, residual_ids;
  for (std::size_t k = 0; k < plain.size(); ++k) {
    // The tracks come first and are the same (their ids come later: residuals take ids from the
    // same space); then one residual box per frame.
    ASSERT_EQ(with_residual[k].size(), plain[k].size() + (k == 0 ? 2u : 1u)) << "frame " << k;
    for (std::size_t i = 0; i < plain[k].size(); ++i) {
      track_ids.insert(with_residual[k][i].id);
      EXPECT_EQ(with_residual[k][i].box.center, plain[k][i].box.center);
      EXPECT_EQ(with_residual[k][i].hits, plain[k][i].hits);
      EXPECT_EQ(with_residual[k][i].tracking_score, plain[k][i].tracking_score);
      EXPECT_TRUE(with_residual[k][i].confirmed);
    }
    const Track& residual = with_residual[k].back();
    EXPECT_FALSE(residual.confirmed);  // reported for ranking only
    EXPECT_DOUBLE_EQ(residual.box.center.x(), 30.0 + static_cast<double>(k));
    EXPECT_NEAR(residual.tracking_score, 0.004, 1e-12);
    residual_ids.insert(residual.id);
  }
  // Frame 0: object 1's unreported preliminary is a residual too (ahead of the false one).
  EXPECT_DOUBLE_EQ(with_residual[0][0].box.center.x(), 0.0);
  EXPECT_EQ(residual_ids.size(), 1u);  // the false detection kept one id
  EXPECT_EQ(track_ids.count(*residual_ids.begin()), 0u);
}

TEST(Tracker, ReportedPreliminariesAreNotResidual) {
  NullSink sink;
  TrackerConfig config;
  config.graph.use_velocity = false;
  config.updater.output_preliminary = true;
  config.residual = {true, 0.01};
  Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
  tracker.step(makeFrame(0.0, {makeDetection(0, 0, ObjectClass::kCar, 0.9, 1)}));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_NEAR(tracker.tracks()[0].tracking_score, 0.9, 1e-12);  // the preliminary, not a residual
}

TEST(Tracker, WithKeepIdAtBirthATrackTakesTheIdOfTheResidualItsPreliminaryWas) {
  NullSink sink;
  TrackerConfig config;
  config.graph.use_velocity = false;
  const auto ids_over_time = [&](bool keep) {
    config.residual = {true, 0.01, keep};
    Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
    std::vector<std::vector<Track>> outputs;
    for (int k = 0; k < 3; ++k) {
      tracker.step(makeFrame(0.5 * k, {makeDetection(k, 0, ObjectClass::kCar, 0.9, 1)}));
      outputs.push_back(tracker.tracks());
    }
    return outputs;
  };
  const auto kept = ids_over_time(true);
  // Frame 0: the preliminary, reported as a residual; then the track under the same id, alone.
  ASSERT_EQ(kept[0].size(), 1u);
  EXPECT_NEAR(kept[0][0].tracking_score, 0.009, 1e-12);
  for (std::size_t k = 1; k < kept.size(); ++k) {
    ASSERT_EQ(kept[k].size(), 1u) << "frame " << k;
    EXPECT_EQ(kept[k][0].id, kept[0][0].id);
    EXPECT_NEAR(kept[k][0].tracking_score, 0.9, 1e-12);
  }
  const auto fresh = ids_over_time(false);
  ASSERT_EQ(fresh[1].size(), 1u);
  EXPECT_NE(fresh[1][0].id, fresh[0][0].id);  // without it: a new id at birth
}

TEST(Tracker, AResidualScoreFollowsTheChosenScore) {
  NullSink sink;
  TrackerConfig config;
  config.graph.use_velocity = false;
  const auto first_frame = [&](TrackScore score) {
    config.residual = {true, 0.01, false, score};
    Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
    // A true detection (the oracle's probability 1) and a false one (0), both residuals.
    tracker.step(makeFrame(0.0, {makeDetection(0, 0, ObjectClass::kCar, 0.9, 1),
                                 makeDetection(30, 0, ObjectClass::kCar, 0.4)}));
    return tracker.tracks();
  };
  const auto detection = first_frame(TrackScore::kDetection);
  const auto classifier = first_frame(TrackScore::kClassifier);
  const auto geometric = first_frame(TrackScore::kGeometric);
  ASSERT_EQ(detection.size(), 2u);
  ASSERT_EQ(classifier.size(), 2u);
  ASSERT_EQ(geometric.size(), 2u);
  EXPECT_NEAR(detection[0].tracking_score, 0.009, 1e-12);
  EXPECT_NEAR(detection[1].tracking_score, 0.004, 1e-12);
  EXPECT_NEAR(classifier[0].tracking_score, 0.01, 1e-12);
  EXPECT_NEAR(classifier[1].tracking_score, 0.0, 1e-12);
  EXPECT_NEAR(geometric[0].tracking_score, 0.01 * std::sqrt(0.9), 1e-12);
  EXPECT_NEAR(geometric[1].tracking_score, 0.0, 1e-12);
}
