// The graph builder truncates detection edges with a PCL KD-tree radius search; this pins down the
// PCL behaviour it relies on (squared distances, inclusive radius, no hit for an empty cloud).
#include <gtest/gtest.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <vector>

namespace {
pcl::PointCloud<pcl::PointXYZ>::Ptr cloudOf(const std::vector<pcl::PointXYZ>& points) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : points) cloud->push_back(p);
  return cloud;
}
}  // namespace

TEST(PclKdTree, RadiusSearchFindsExactlyTheKnownNeighbours) {
  const auto cloud = cloudOf({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {3, 3, 0}, {-0.5F, 0.5F, 0}});
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);

  std::vector<int> indices;
  std::vector<float> squared_distances;
  const int found = tree.radiusSearch(pcl::PointXYZ(0, 0, 0), 1.5, indices, squared_distances);
  ASSERT_EQ(found, 3);
  std::vector<int> sorted = indices;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{0, 1, 4}));
  for (std::size_t n = 0; n < indices.size(); ++n) {
    const auto& p = (*cloud)[indices[n]];
    EXPECT_FLOAT_EQ(squared_distances[n], p.x * p.x + p.y * p.y + p.z * p.z);
  }
}

TEST(PclKdTree, RadiusSearchAroundAnotherQuery) {
  const auto cloud = cloudOf({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {3, 3, 0}});
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<int> indices;
  std::vector<float> squared_distances;
  EXPECT_EQ(tree.radiusSearch(pcl::PointXYZ(3, 2.5F, 0), 1.0, indices, squared_distances), 1);
  EXPECT_EQ(indices.front(), 3);
  EXPECT_EQ(tree.radiusSearch(pcl::PointXYZ(10, 10, 10), 1.0, indices, squared_distances), 0);
}
