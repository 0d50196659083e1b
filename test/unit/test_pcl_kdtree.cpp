// The graph builder truncates edges with PCL's batched KD-tree radius search
// (pcl::search::FlannSearch); this pins down the PCL behaviour it relies on: one neighbour list
// per query point, indices into the tree's cloud, the radius in metres (not squared), outputs
// reshaped to each batch.
#include <gtest/gtest.h>
#include <pcl/point_types.h>
#include <pcl/search/flann_search.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {
pcl::PointCloud<pcl::PointXYZ>::Ptr cloudOf(const std::vector<pcl::PointXYZ>& points) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : points) cloud->push_back(p);
  return cloud;
}

std::vector<int> sorted(std::vector<int> indices) {
  std::sort(indices.begin(), indices.end());
  return indices;
}
}  // namespace

TEST(PclKdTree, BatchedRadiusSearchGivesEachQueryItsNeighbours) {
  const auto cloud = cloudOf({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {3, 3, 0}, {-0.5F, 0.5F, 0}});
  pcl::search::FlannSearch<pcl::PointXYZ> tree(false);
  tree.setInputCloud(cloud);
  const auto queries = cloudOf({{0, 0, 0}, {3, 2.5F, 0}, {10, 10, 10}});

  std::vector<pcl::Indices> neighbours;
  std::vector<std::vector<float>> squared_distances;
  tree.radiusSearch(*queries, pcl::Indices(), 1.5, neighbours, squared_distances);
  ASSERT_EQ(neighbours.size(), 3u);
  EXPECT_EQ(sorted(neighbours[0]), (std::vector<int>{0, 1, 4}));
  EXPECT_EQ(neighbours[1], (std::vector<int>{3}));
  EXPECT_TRUE(neighbours[2].empty());
  for (std::size_t n = 0; n < neighbours[0].size(); ++n) {
    const auto& p = (*cloud)[neighbours[0][n]];
    EXPECT_FLOAT_EQ(squared_distances[0][n], p.x * p.x + p.y * p.y + p.z * p.z);
  }

  // The builder reuses the output buffers across batches of other sizes.
  tree.radiusSearch(*cloudOf({{0, 2.2F, 0}}), pcl::Indices(), 0.5, neighbours, squared_distances);
  ASSERT_EQ(neighbours.size(), 1u);
  EXPECT_EQ(neighbours[0], (std::vector<int>{2}));
}

TEST(PclKdTree, BatchedSearchMatchesSinglePointSearches) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  auto queries = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int k = 0; k < 200; ++k) {
    cloud->push_back({static_cast<float>(std::fmod(k * 7.3, 50.0)),
                      static_cast<float>(std::fmod(k * 3.1, 40.0)), 0.0F});
    queries->push_back({static_cast<float>(std::fmod(k * 5.7, 50.0)),
                        static_cast<float>(std::fmod(k * 2.9, 40.0)), 0.0F});
  }
  pcl::search::FlannSearch<pcl::PointXYZ> tree(false);
  tree.setInputCloud(cloud);
  std::vector<pcl::Indices> neighbours;
  std::vector<std::vector<float>> squared_distances;
  tree.radiusSearch(*queries, pcl::Indices(), 4.0, neighbours, squared_distances);
  ASSERT_EQ(neighbours.size(), queries->size());
  std::size_t found = 0;
  for (std::size_t q = 0; q < queries->size(); ++q) {
    std::vector<int> brute_force;
    for (std::size_t p = 0; p < cloud->size(); ++p) {
      const float dx = (*cloud)[p].x - (*queries)[q].x;
      const float dy = (*cloud)[p].y - (*queries)[q].y;
      if (dx * dx + dy * dy <= 16.0F) brute_force.push_back(static_cast<int>(p));
    }
    EXPECT_EQ(sorted(neighbours[q]), brute_force) << "query " << q;
    found += brute_force.size();
  }
  EXPECT_GT(found, queries->size());  // the case is not trivially empty
}
