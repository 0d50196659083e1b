// Graph construction of Sec. 3.1: node and edge features, truncation, track nodes and track edges.
#include <gtest/gtest.h>

#include <cmath>

#include "ogr3mot/graph_builder.h"
#include "test_helpers.h"

using namespace ogr3mot;
using test::makeDetection;
using test::makeFrame;

namespace {

GraphBuilderConfig gates(double car_speed, double car_margin, double ped_speed, double ped_margin) {
  GraphBuilderConfig config;
  config.gates[classIndex(ObjectClass::kCar)] = {car_speed, car_margin, 5.0};
  config.gates[classIndex(ObjectClass::kPedestrian)] = {ped_speed, ped_margin, 1.0};
  return config;
}

std::vector<float> row(const std::vector<float>& features, std::size_t r, int dim) {
  return {features.begin() + r * dim, features.begin() + (r + 1) * dim};
}

// Whether the graph holds an edge between the first detection of the first frame and detection
// `index` of the newest frame.
bool hasEdgeToNewest(const TrackingGraph& graph, std::int32_t index) {
  for (std::size_t e = 0; e < graph.numDetectionEdges(); ++e) {
    const auto& target = graph.detection_refs[graph.detection_edge_target[e]];
    if (graph.detection_edge_source[e] == 0 && target.index == index &&
        graph.detection_frame[graph.detection_edge_target[e]] == graph.num_frames - 1) {
      return true;
    }
  }
  return false;
}

}  // namespace

TEST(GraphBuilder, DetectionNodeFeaturesAreCentredOnTheMeanOfAllDetections) {
  Detection car = makeDetection(2.0, 0.0, ObjectClass::kCar, 0.8);
  car.box.yaw = M_PI / 2;
  car.has_velocity = true;
  car.velocity = {1.0, 2.0};
  const Detection pedestrian = makeDetection(4.0, 2.0, ObjectClass::kPedestrian, 0.6);
  Frame frame = makeFrame(0.0, {car, pedestrian});
  frame.ego_pose.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  FrameWindow window(3);
  window.push(0, frame);

  TrackingGraph graph;
  GraphBuilder(GraphBuilderConfig{}).build(window, {}, graph);
  ASSERT_EQ(graph.numDetections(), 2u);
  ASSERT_EQ(graph.detection_features.size(), 2u * kDetectionFeatureDim);
  const std::vector<float> f = row(graph.detection_features, 0, kDetectionFeatureDim);
  const std::vector<float> expected = {-1, -1, 0, 2, 4, 1.5, 1, 2,    1, 0,
                                       0,  0,  1, 0, 0, 0,   0, 0.8F, 1};
  ASSERT_EQ(f.size(), expected.size());
  for (std::size_t k = 0; k < f.size(); ++k)
    EXPECT_NEAR(f[k], expected[k], 1e-6) << "feature " << k;
  const std::vector<float> p = row(graph.detection_features, 1, kDetectionFeatureDim);
  EXPECT_FLOAT_EQ(p[0], 1.0F);
  EXPECT_FLOAT_EQ(p[10 + classIndex(ObjectClass::kPedestrian)], 1.0F);
  EXPECT_FLOAT_EQ(p[18], std::hypot(3.0F, 2.0F));
  EXPECT_EQ(graph.numDetectionEdges(), 0u);  // a single frame has no detection edges
}

TEST(GraphBuilder, VelocityFeaturesAreZeroWhenTheSchemaTurnsThemOff) {
  Detection car = makeDetection(0.0, 0.0);
  car.has_velocity = true;
  car.velocity = {3.0, 4.0};
  FrameWindow window(3);
  window.push(0, makeFrame(0.0, {car}));
  GraphBuilderConfig config;
  config.use_velocity = false;
  TrackingGraph graph;
  GraphBuilder(config).build(window, {}, graph);
  EXPECT_FLOAT_EQ(graph.detection_features[6], 0.0F);
  EXPECT_FLOAT_EQ(graph.detection_features[7], 0.0F);
}

TEST(GraphBuilder, DetectionEdgeFeaturesFromEarlierToLater) {
  Detection a = makeDetection(0.0, 0.0);
  a.has_velocity = true;
  a.velocity = {2.0, 0.0};
  Detection b = makeDetection(1.5, 0.5);
  b.box.width = 2.2;
  b.has_velocity = true;
  b.velocity = {2.0, 0.0};
  FrameWindow window(3);
  window.push(0, makeFrame(0.0, {a}));
  window.push(1, makeFrame(0.5, {b}));
  TrackingGraph graph;
  GraphBuilder(GraphBuilderConfig{}).build(window, {}, graph);
  ASSERT_EQ(graph.numDetectionEdges(), 1u);
  EXPECT_EQ(graph.detection_edge_source[0], 0);
  EXPECT_EQ(graph.detection_edge_target[0], 1);
  const std::vector<float> expected = {0.5F, 1.5F, 0.5F, 0, 0.2F, 0, 0, 0.5F, 0.5F, -0.5F, -0.5F};
  for (int k = 0; k < kDetectionEdgeFeatureDim; ++k) {
    EXPECT_NEAR(graph.detection_edge_features[k], expected[k], 1e-6) << "feature " << k;
  }

  // Without velocity the constant-velocity features fall back to zero velocity.
  GraphBuilderConfig no_velocity;
  no_velocity.use_velocity = false;
  GraphBuilder(no_velocity).build(window, {}, graph);
  EXPECT_NEAR(graph.detection_edge_features[7], 1.5F, 1e-6);
  EXPECT_NEAR(graph.detection_edge_features[9], -1.5F, 1e-6);
}

// Truncation: the gate is max_speed * dt + margin per class; one config at 2 Hz and at 10 Hz.
TEST(GraphBuilder, TruncationKeepsEdgesJustInsideAndDropsJustOutsideTheGate) {
  const GraphBuilderConfig config = gates(10.0, 1.0, 2.0, 0.5);
  for (const double dt : {0.5, 0.1}) {
    for (const ObjectClass object_class : {ObjectClass::kCar, ObjectClass::kPedestrian}) {
      const double gate = object_class == ObjectClass::kCar ? 10.0 * dt + 1.0 : 2.0 * dt + 0.5;
      FrameWindow window(3);
      window.push(0, makeFrame(0.0, {makeDetection(0.0, 0.0, object_class)}));
      window.push(1, makeFrame(dt, {makeDetection(0.0, gate - 0.01, object_class),
                                    makeDetection(gate + 0.01, 0.0, object_class)}));
      TrackingGraph graph;
      GraphBuilder builder(config);
      EXPECT_DOUBLE_EQ(builder.detectionEdgeGate(object_class, dt), gate);
      builder.build(window, {}, graph);
      EXPECT_TRUE(hasEdgeToNewest(graph, 0)) << className(object_class) << " dt " << dt;
      EXPECT_FALSE(hasEdgeToNewest(graph, 1)) << className(object_class) << " dt " << dt;
      EXPECT_EQ(graph.numDetectionEdges(), 1u);
    }
  }
}

TEST(GraphBuilder, DetectionEdgesJoinOnlyTheSameClassAtDifferentFrames) {
  FrameWindow window(3);
  window.push(0, makeFrame(0.0, {makeDetection(0, 0), makeDetection(1, 0)}));
  window.push(1, makeFrame(0.5, {makeDetection(0.5, 0, ObjectClass::kPedestrian)}));
  window.push(2, makeFrame(1.0, {makeDetection(0.2, 0)}));
  TrackingGraph graph;
  GraphBuilder(GraphBuilderConfig{}).build(window, {}, graph);
  // Only the two frame-0 cars to the frame-2 car; never frame 0 to frame 0, never car to person.
  ASSERT_EQ(graph.numDetectionEdges(), 2u);
  for (std::size_t e = 0; e < 2; ++e) {
    EXPECT_EQ(graph.detection_frame[graph.detection_edge_source[e]], 0);
    EXPECT_EQ(graph.detection_frame[graph.detection_edge_target[e]], 2);
    EXPECT_NEAR(graph.detection_edge_features[e * kDetectionEdgeFeatureDim], 1.0F, 1e-6);
  }
}

TEST(GraphBuilder, TrackNodesStartAtBirthAndTheNewestIsThePrediction) {
  FrameWindow window(3);
  window.push(10, makeFrame(0.0, {makeDetection(0, 0)}));
  window.push(11, makeFrame(0.5, {makeDetection(1, 0)}));
  window.push(12, makeFrame(1.0, {makeDetection(2, 0)}));
  TrackRecord track;
  track.id = 7;
  track.history.push_back({11, makeDetection(1.1, 0.0).box});  // born at frame 11
  track.predicted = makeDetection(2.2, 0.0).box;
  track.addGtVote(3);
  TrackingGraph graph;
  GraphBuilder(GraphBuilderConfig{}).build(window, {track}, graph);
  ASSERT_EQ(graph.numTrackNodes(), 2u);
  EXPECT_EQ(graph.track_node_frame[0], 1);
  EXPECT_EQ(graph.track_node_frame[1], 2);
  EXPECT_EQ(graph.track_ids, std::vector<std::uint32_t>{7});
  EXPECT_EQ(graph.track_gt, std::vector<std::int64_t>{3});
  // Centred like the detections (mean x = 1): x of the nodes is 0.1 and 1.2.
  EXPECT_NEAR(graph.track_features[0], 0.1F, 1e-6);
  EXPECT_NEAR(graph.track_features[kTrackFeatureDim], 1.2F, 1e-6);
  EXPECT_FLOAT_EQ(graph.track_features[7], 1.0F);  // cos(0)
  EXPECT_FLOAT_EQ(graph.track_features[8 + classIndex(ObjectClass::kCar)], 1.0F);
  // One track edge per track node, to the detection of the same frame.
  ASSERT_EQ(graph.numTrackEdges(), 2u);
  EXPECT_EQ(graph.track_edge_detection[0], 1);
  EXPECT_EQ(graph.track_edge_detection[1], 2);
}

TEST(GraphBuilder, TrackEdgeFeaturesClassRestrictionAndGate) {
  Detection near_car = makeDetection(1.0, 0.0);
  near_car.box.length = 4.5;
  near_car.box.yaw = -0.3;
  const Detection far_car = makeDetection(5.5, 0.0);  // beyond the 5 m car gate
  const Detection near_person = makeDetection(0.0, 0.5, ObjectClass::kPedestrian);
  FrameWindow window(3);
  window.push(0, makeFrame(0.0, {near_car, far_car, near_person}));
  TrackRecord track;
  track.predicted = makeDetection(0.0, 0.0).box;
  track.predicted.yaw = 0.2;

  GraphBuilderConfig config = gates(10.0, 1.0, 2.0, 0.5);
  TrackingGraph graph;
  GraphBuilder(config).build(window, {track}, graph);
  ASSERT_EQ(graph.numTrackEdges(), 1u);
  EXPECT_EQ(graph.track_edge_detection[0], 0);
  EXPECT_NEAR(graph.track_edge_features[0], 1.0F, 1e-6);
  EXPECT_NEAR(graph.track_edge_features[1], 0.5F, 1e-6);
  EXPECT_NEAR(graph.track_edge_features[2], 0.5F, 1e-6);

  config.track_edges_same_class_only = false;
  GraphBuilder(config).build(window, {track}, graph);
  EXPECT_EQ(graph.numTrackEdges(), 2u);  // + the pedestrian
  config.gate_track_edges = false;
  GraphBuilder(config).build(window, {track}, graph);
  EXPECT_EQ(graph.numTrackEdges(), 3u);  // + the far car
}

TEST(GraphBuilder, EmptyWindowAndEmptyFramesGiveAnEmptyGraph) {
  FrameWindow window(3);
  TrackingGraph graph;
  GraphBuilder builder{GraphBuilderConfig{}};
  builder.build(window, {}, graph);
  EXPECT_EQ(graph.numDetections(), 0u);
  window.push(0, makeFrame(0.0, {}));
  window.push(1, makeFrame(0.5, {}));
  TrackRecord track;
  builder.build(window, {track}, graph);
  EXPECT_EQ(graph.numDetections(), 0u);
  EXPECT_EQ(graph.numTrackNodes(), 1u);
  EXPECT_EQ(graph.numTrackEdges(), 0u);
}

namespace {

// A dense, moving scene: `count` cars and pedestrians that advance 1 m per frame, plus clutter.
Frame movingScene(int frame, int count) {
  std::vector<Detection> detections;
  for (int k = 0; k < count; ++k) {
    const ObjectClass object_class = k % 3 == 0 ? ObjectClass::kPedestrian : ObjectClass::kCar;
    detections.push_back(makeDetection(3.0 * k + frame, 0.7 * (k % 5), object_class, 0.5));
    detections.push_back(makeDetection(2.0 * k - 1.3 * frame, 6.0 + 0.4 * (k % 7), object_class));
  }
  return makeFrame(0.5 * frame, detections);
}

void expectSameGraph(const TrackingGraph& a, const TrackingGraph& b) {
  EXPECT_EQ(a.num_frames, b.num_frames);
  EXPECT_EQ(a.detection_features, b.detection_features);
  EXPECT_EQ(a.detection_refs, b.detection_refs);
  EXPECT_EQ(a.track_features, b.track_features);
  EXPECT_EQ(a.detection_edge_source, b.detection_edge_source);
  EXPECT_EQ(a.detection_edge_target, b.detection_edge_target);
  EXPECT_EQ(a.detection_edge_features, b.detection_edge_features);
  EXPECT_EQ(a.track_edge_track_node, b.track_edge_track_node);
  EXPECT_EQ(a.track_edge_detection, b.track_edge_detection);
  EXPECT_EQ(a.track_edge_features, b.track_edge_features);
}

}  // namespace

// The builder keeps each frame's trees and the detection edges between frames while they stay in
// the window: a builder that has seen the stream builds exactly the graph a fresh one builds.
TEST(GraphBuilder, KeptFrameIndicesGiveTheGraphOfAFreshBuilder) {
  FrameWindow window(3);
  GraphBuilder streaming(GraphBuilderConfig{});
  TrackRecord track;
  track.id = 1;
  for (int frame = 0; frame < 7; ++frame) {
    window.push(frame, movingScene(frame, 12));
    track.predicted = makeDetection(frame, 0.0).box;
    if (frame > 0) track.history.push_back({frame - 1, makeDetection(frame - 1, 0.1).box});
    if (track.history.size() > 2) track.history.erase(track.history.begin());
    TrackingGraph kept;
    TrackingGraph fresh;
    streaming.build(window, {track}, kept);
    GraphBuilder(GraphBuilderConfig{}).build(window, {track}, fresh);
    if (frame > 0) ASSERT_GT(fresh.numDetectionEdges(), 0u);
    expectSameGraph(kept, fresh);
  }
}

// What the builder kept is keyed by the frames themselves, not by their sequence numbers: another
// window with the same sequence numbers and other detections gets its own edges.
TEST(GraphBuilder, KeptIndicesNeverLeakIntoAnotherWindow) {
  GraphBuilder builder(GraphBuilderConfig{});
  FrameWindow first(3);
  FrameWindow second(3);
  for (int frame = 0; frame < 3; ++frame) {
    first.push(frame, movingScene(frame, 12));
    second.push(frame, movingScene(frame + 5, 4));
  }
  TrackingGraph graph;
  TrackingGraph fresh;
  builder.build(first, {}, graph);
  builder.build(second, {}, graph);
  GraphBuilder(GraphBuilderConfig{}).build(second, {}, fresh);
  expectSameGraph(graph, fresh);
  builder.build(first, {}, graph);  // and back: the first window's frames are indexed anew
  GraphBuilder(GraphBuilderConfig{}).build(first, {}, fresh);
  expectSameGraph(graph, fresh);
}

// Each pair of frames is searched once: every detection edge of the newest graph that joins two
// older frames is one the previous graph already had (same nodes, same features).
TEST(GraphBuilder, EdgesBetweenOlderFramesAreThoseOfThePreviousGraph) {
  FrameWindow window(3);
  GraphBuilder builder(GraphBuilderConfig{});
  TrackingGraph previous;
  TrackingGraph graph;
  for (int frame = 0; frame < 3; ++frame) window.push(frame, movingScene(frame, 12));
  builder.build(window, {}, previous);
  window.push(3, movingScene(3, 12));
  builder.build(window, {}, graph);
  std::size_t carried = 0;
  for (std::size_t e = 0; e < graph.numDetectionEdges(); ++e) {
    const DetectionRef& source = graph.detection_refs[graph.detection_edge_source[e]];
    const DetectionRef& target = graph.detection_refs[graph.detection_edge_target[e]];
    if (target.frame_sequence == 3) continue;
    bool found = false;
    for (std::size_t p = 0; p < previous.numDetectionEdges() && !found; ++p) {
      found = previous.detection_refs[previous.detection_edge_source[p]] == source &&
              previous.detection_refs[previous.detection_edge_target[p]] == target &&
              row(previous.detection_edge_features, p, kDetectionEdgeFeatureDim) ==
                  row(graph.detection_edge_features, e, kDetectionEdgeFeatureDim);
    }
    EXPECT_TRUE(found) << "edge " << source.frame_sequence << ":" << source.index << " -> "
                       << target.frame_sequence << ":" << target.index;
    ++carried;
  }
  EXPECT_GT(carried, 0u);
}

TEST(GraphBuilder, TheEdgeBudgetKeepsEachNodesNearestEdges) {
  // 20 cars 0.1 m apart in two frames: every pair is within the gate.
  std::vector<Detection> cars;
  for (int k = 0; k < 20; ++k) cars.push_back(makeDetection(0.1 * k, 0));
  FrameWindow window(3);
  window.push(0, makeFrame(0.0, cars));
  window.push(1, makeFrame(0.5, cars));
  GraphBuilderConfig config;
  TrackingGraph unlimited;
  GraphBuilder(config).build(window, {}, unlimited);
  EXPECT_EQ(unlimited.numDetectionEdges(), 400u);
  config.max_edges_per_node = 3;
  GraphBuilder capped(config);
  TrackingGraph graph;
  capped.build(window, {}, graph);
  ASSERT_EQ(graph.numDetectionEdges(), 60u);  // 3 per earlier detection
  EXPECT_EQ(capped.droppedEdges(), 340u);
  for (std::size_t e = 0; e < graph.numDetectionEdges(); ++e) {
    const auto a = graph.detection_refs[graph.detection_edge_source[e]].index;
    const auto b = graph.detection_refs[graph.detection_edge_target[e]].index;
    EXPECT_LE(std::abs(a - b), 2) << "kept an edge that is not among the nearest";
  }
}
