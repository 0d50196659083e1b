// Padding a graph to its CUDA-graph buckets (graph_padding.h): the sizes, the layout of the
// padded rows, and the refusal of a graph that does not fit.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ogr3mot/graph_padding.h"

namespace ogr3mot {
namespace {

// 3 detections, 2 track nodes, 2 detection edges, 1 track edge; features numbered so that
// every real value is non-zero.
TrackingGraph smallGraph() {
  TrackingGraph g;
  for (int k = 0; k < 3 * kDetectionFeatureDim; ++k) g.detection_features.push_back(k + 1.0F);
  for (int k = 0; k < 2 * kTrackFeatureDim; ++k) g.track_features.push_back(k + 1.0F);
  for (int k = 0; k < 2 * kDetectionEdgeFeatureDim; ++k)
    g.detection_edge_features.push_back(k + 1.0F);
  for (int k = 0; k < kTrackEdgeFeatureDim; ++k) g.track_edge_features.push_back(k + 1.0F);
  g.detection_edge_source = {0, 1};
  g.detection_edge_target = {1, 2};
  g.track_edge_track_node = {1};
  g.track_edge_detection = {2};
  return g;
}

TEST(GraphPadding, BucketsAreOnePowerOfTwoForEveryKindWithRoomForThePaddingRow) {
  TrackingGraph g = smallGraph();
  EXPECT_EQ(bucketsFor(g), (GraphBuckets{16, 16, 16, 16}));
  g.detection_features.resize(15 * kDetectionFeatureDim);  // 15 + padding row fit 16
  EXPECT_EQ(bucketsFor(g), (GraphBuckets{16, 16, 16, 16}));
  g.detection_edge_source.resize(16);  // 16 + padding need 32, for every kind
  EXPECT_EQ(bucketsFor(g), (GraphBuckets{32, 32, 32, 32}));
  g.track_edge_detection.resize(600);
  EXPECT_EQ(bucketsFor(g), (GraphBuckets{1024, 1024, 1024, 1024}));
  EXPECT_EQ(bucketsFor(TrackingGraph{}, 4), (GraphBuckets{4, 4, 4, 4}));
}

TEST(GraphPadding, RealRowsStayAndPaddedEdgesJoinOnlyThePaddingNodes) {
  const TrackingGraph g = smallGraph();
  TrackingGraph padded;
  padGraph(g, bucketsFor(g), padded);
  ASSERT_EQ(padded.detection_features.size(), 16U * kDetectionFeatureDim);
  ASSERT_EQ(padded.track_features.size(), 16U * kTrackFeatureDim);
  ASSERT_EQ(padded.detection_edge_features.size(), 16U * kDetectionEdgeFeatureDim);
  ASSERT_EQ(padded.track_edge_features.size(), 16U * kTrackEdgeFeatureDim);
  for (std::size_t k = 0; k < padded.detection_features.size(); ++k) {
    const float expected = k < g.detection_features.size() ? g.detection_features[k] : 0.0F;
    EXPECT_EQ(padded.detection_features[k], expected);
  }
  ASSERT_EQ(padded.detection_edge_source.size(), 16U);
  ASSERT_EQ(padded.track_edge_detection.size(), 16U);
  for (std::size_t e = 0; e < 16; ++e) {
    const bool real_detection_edge = e < g.detection_edge_source.size();
    EXPECT_EQ(padded.detection_edge_source[e],
              real_detection_edge ? g.detection_edge_source[e] : 3);
    EXPECT_EQ(padded.detection_edge_target[e],
              real_detection_edge ? g.detection_edge_target[e] : 3);
    const bool real_track_edge = e < g.track_edge_detection.size();
    EXPECT_EQ(padded.track_edge_track_node[e], real_track_edge ? 1 : 2);  // N_T = 2 pads
    EXPECT_EQ(padded.track_edge_detection[e], real_track_edge ? 2 : 3);   // N_D = 3 pads
  }
}

TEST(GraphPadding, AGraphLargerThanItsBucketsIsRefused) {
  const TrackingGraph g = smallGraph();
  TrackingGraph padded;
  EXPECT_THROW(padGraph(g, GraphBuckets{3, 16, 16, 16}, padded), std::invalid_argument);
  EXPECT_NO_THROW(padGraph(g, GraphBuckets{4, 3, 3, 2}, padded));
}

}  // namespace
}  // namespace ogr3mot
