#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <opencv2/core.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "ogr3mot/box.h"
#include "ogr3mot/object_class.h"

namespace ogr3mot {

struct BevStyle {
  int width_px = 800;
  int height_px = 800;
  double metres_per_pixel = 0.125;  // 800 px = 100 m
  std::size_t trail_length = 30;    // past positions drawn behind each track
};

// A box drawn in the view, in the world (tracking) frame.
struct BevBox {
  Box3D box;
  ObjectClass object_class = ObjectClass::kCar;
  std::uint32_t id = 0;  // tracks only
};

// Everything of one frame the view shows.
struct BevFrame {
  Eigen::Vector2d ego_position = Eigen::Vector2d::Zero();  // world xy; the view's centre
  double ego_yaw = 0.0;  // the view turns with the ego: heading up
  std::vector<BevBox> detections;
  std::vector<BevBox> tracks;
  std::vector<BevBox> ground_truth;  // empty when unknown
  std::string caption;
};

// Draws bird's-eye views: detections as grey outlines, ground truth as thin white outlines,
// tracks in a colour of their id with the id, a heading tick and a trail of their past
// positions, and range rings around the ego. Owns the trails, so frames are given in time order;
// the same renderer serves the BevImageNodelet and the offline ogr3mot_bev tool.
class BevRenderer {
 public:
  explicit BevRenderer(BevStyle style = {});

  cv::Mat render(const BevFrame& frame);
  void reset() { trails_.clear(); }

  // A distinct, stable colour per track id (BGR).
  static cv::Scalar trackColour(std::uint32_t id);

 private:
  cv::Point2f toPixel(const Eigen::Vector2d& world) const;
  void drawBox(cv::Mat& image, const BevBox& box, const cv::Scalar& colour, int thickness) const;
  void drawRings(cv::Mat& image) const;
  void drawLegend(cv::Mat& image, const BevFrame& frame) const;
  void updateTrails(const BevFrame& frame);

  BevStyle style_;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double yaw_ = 0.0;
  std::unordered_map<std::uint32_t, std::deque<Eigen::Vector2d>> trails_;
};

}  // namespace ogr3mot
