// Id continuity: a new internal id takes a vanished reported id nearby, and an earlier holder
// takes it back (docs/benchmarks.md, fifteenth round).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "ogr3mot/id_continuity.h"
#include "ogr3mot/oracle_classifier.h"
#include "ogr3mot/tracker.h"
#include "test_helpers.h"

using namespace ogr3mot;
using test::carAndPedestrianGates;
using test::makeDetection;
using test::makeFrame;
using test::NullSink;

namespace {

Track at(std::uint32_t id, double x, ObjectClass object_class = ObjectClass::kCar) {
  Track track;
  track.id = id;
  track.box.center = {x, 0.0, 0.5};
  track.object_class = object_class;
  return track;
}

constexpr double kForgetAfter = 1.5;

// The reported ids of one frame.
std::vector<std::uint32_t> report(IdContinuity& ids, double timestamp, std::vector<Track> tracks) {
  ids.apply(timestamp, kForgetAfter, tracks);
  std::vector<std::uint32_t> reported;
  for (const Track& track : tracks) reported.push_back(track.id);
  return reported;
}

using Ids = std::vector<std::uint32_t>;

}  // namespace

TEST(IdContinuity, AVanishedIdPassesToANewOneOfItsClassWithinTheGapAndTheGate) {
  IdContinuity ids({true, 0.35}, carAndPedestrianGates());
  EXPECT_EQ(report(ids, 0.0, {at(5, 0.0), at(6, 50.0)}), (Ids{5, 6}));
  EXPECT_EQ(report(ids, 0.1, {at(6, 50.0)}), (Ids{6}));
  // 0.2 s after id 5's last box: a car 3 m away takes it; a pedestrian there does not.
  EXPECT_EQ(report(ids, 0.2, {at(9, 3.0), at(10, 0.0, ObjectClass::kPedestrian), at(6, 50.0)}),
            (Ids{5, 10, 6}));
  // Beyond the gate (6 m after 0.2 s) or the gap (0.35 s): its own id.
  EXPECT_EQ(report(ids, 0.4, {at(11, 10.0), at(6, 50.0)}), (Ids{11, 6}));
  EXPECT_EQ(report(ids, 0.45, {at(6, 50.0)}), (Ids{6}));
  EXPECT_EQ(report(ids, 0.85, {at(12, 10.0), at(6, 50.0)}), (Ids{12, 6}));
  // The passed-on id stays with its new holder.
  EXPECT_EQ(report(ids, 0.95, {at(9, 4.0), at(12, 10.0)}), (Ids{5, 12}));
}

TEST(IdContinuity, NearestPairsFirstAndEachVanishedIdOnce) {
  IdContinuity ids({true, 0.35}, carAndPedestrianGates());
  report(ids, 0.0, {at(1, 0.0), at(2, 10.0)});
  // Both new cars are within reach of both vanished ids; each takes the nearer one.
  EXPECT_EQ(report(ids, 0.2, {at(3, 9.0), at(4, 1.0)}), (Ids{2, 1}));
  // Two new cars near one vanished id: the nearer takes it.
  report(ids, 0.3, {at(30, 20.0)});
  EXPECT_EQ(report(ids, 0.4, {at(7, 22.0), at(8, 21.0)}), (Ids{7, 30}));
}

TEST(IdContinuity, WithPredictMotionTheGateFollowsTheVanishedBoxsLastVelocity) {
  const auto heir = [](bool predict_motion) {
    IdContinuity ids({true, 0.35, predict_motion}, carAndPedestrianGates());
    // Id 1 drives at 10 m/s (x = -1, then 0); id 2 stands at x = 4.5. Both vanish.
    report(ids, 0.0, {at(1, -1.0), at(2, 4.5)});
    report(ids, 0.1, {at(1, 0.0), at(2, 4.5)});
    // 0.2 s later a new car at x = 2.4: 2.4 m from id 1's last box, 2.1 m from id 2's, 0.4 m
    // from where id 1 would be now.
    return report(ids, 0.3, {at(7, 2.4)});
  };
  EXPECT_EQ(heir(false), (Ids{2}));
  EXPECT_EQ(heir(true), (Ids{1}));
}

TEST(IdContinuity, AnEarlierHolderTakesItsIdBackAndTheLaterOneRevertsToItsOwn) {
  IdContinuity ids({true, 0.35}, carAndPedestrianGates());
  report(ids, 0.0, {at(5, 0.0)});
  EXPECT_EQ(report(ids, 0.1, {at(9, 2.0)}), (Ids{5}));  // 5 coasts unreported: 9 takes its id
  EXPECT_EQ(report(ids, 0.2, {at(9, 3.0), at(5, 0.5)}), (Ids{9, 5}));  // both: 5 is older
  EXPECT_EQ(report(ids, 0.3, {at(9, 4.0)}), (Ids{9}));                 // 9 keeps its own
  // The holder comes back while the later one is not reported.
  report(ids, 1.0, {at(20, 30.0)});
  EXPECT_EQ(report(ids, 1.1, {at(21, 32.0)}), (Ids{20}));
  EXPECT_EQ(report(ids, 1.2, {at(20, 33.0)}), (Ids{20}));
  EXPECT_EQ(report(ids, 1.3, {at(21, 34.0), at(20, 33.5)}), (Ids{21, 20}));
}

TEST(IdContinuity, AForgottenIdThatComesBackTakesItsOwnIdBack) {
  IdContinuity ids({true, 0.35}, carAndPedestrianGates());
  report(ids, 0.0, {at(5, 0.0)});
  EXPECT_EQ(report(ids, 0.1, {at(9, 1.0)}), (Ids{5}));
  EXPECT_EQ(report(ids, 2.0, {at(9, 1.0)}), (Ids{5}));  // 5 is forgotten (1.5 s unreported)
  EXPECT_EQ(report(ids, 2.1, {at(9, 1.0), at(5, 40.0)}), (Ids{9, 5}));
}

TEST(IdContinuity, ReportedIdsStayUniqueInEveryFrame) {
  // Random objects that vanish and come back, new ids born next to them: whatever passes on,
  // one frame never reports an id twice.
  IdContinuity ids({true, 0.35}, carAndPedestrianGates());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<std::uint32_t> alive{1, 2, 3, 4, 5, 6};
  std::uint32_t next = 7;
  for (int k = 0; k < 400; ++k) {
    std::vector<Track> tracks;
    for (std::uint32_t& id : alive) {
      if (uniform(random) < 0.05) id = next++;  // the object is reported under a new id
      if (uniform(random) < 0.3) continue;      // not reported in this frame
      tracks.push_back(at(id, 3.0 * (id % 6) + uniform(random)));
    }
    ids.apply(0.1 * k, kForgetAfter, tracks);
    std::set<std::uint32_t> seen;
    for (const Track& track : tracks) {
      EXPECT_TRUE(seen.insert(track.id).second) << "frame " << k << " id " << track.id;
    }
  }
}

TEST(Tracker, IdContinuityKeepsAResidualChainsIdOverAMissedFrameWithoutChangingTheTracks) {
  NullSink sink;
  TrackerConfig config;
  config.graph.use_velocity = false;
  config.residual = {true, 0.01};
  const auto run = [&](bool continuity) {
    config.id_continuity = {continuity, 0.35, false};
    Tracker tracker(config, std::make_unique<OracleClassifier>(), sink);
    std::vector<std::vector<Track>> outputs;
    for (int k = 0; k < 5; ++k) {
      // Object 1 is tracked; a false detection (inactive for the oracle) is missed in frame 2.
      std::vector<Detection> detections{makeDetection(k, 0, ObjectClass::kCar, 0.9, 1)};
      if (k != 2) detections.push_back(makeDetection(30 + k, 0, ObjectClass::kCar, 0.4));
      tracker.step(makeFrame(0.1 * k, detections));
      outputs.push_back(tracker.tracks());
    }
    return outputs;
  };
  const auto plain = run(false);
  const auto continuous = run(true);
  ASSERT_EQ(plain.size(), continuous.size());
  for (std::size_t k = 0; k < plain.size(); ++k) {
    ASSERT_EQ(plain[k].size(), continuous[k].size()) << "frame " << k;
    for (std::size_t i = 0; i < plain[k].size(); ++i) {
      EXPECT_EQ(plain[k][i].box.center, continuous[k][i].box.center);
      EXPECT_EQ(plain[k][i].tracking_score, continuous[k][i].tracking_score);
    }
  }
  const auto residual_id = [](const std::vector<Track>& frame) { return frame.back().id; };
  EXPECT_NE(residual_id(plain[1]), residual_id(plain[3]));  // the chain broke
  EXPECT_EQ(residual_id(continuous[1]), residual_id(continuous[3]));
  EXPECT_EQ(residual_id(continuous[3]), residual_id(continuous[4]));
}
