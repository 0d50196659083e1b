#include "ogr3mot/bev_renderer.h"

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <unordered_set>

namespace ogr3mot {

namespace {
const cv::Scalar kBackground(24, 24, 24);
const cv::Scalar kRing(70, 70, 70);
const cv::Scalar kDetection(130, 130, 130);
const cv::Scalar kGroundTruth(255, 255, 255);
const cv::Scalar kText(230, 230, 230);
constexpr double kRingSpacing = 10.0;  // m
}  // namespace

BevRenderer::BevRenderer(BevStyle style) : style_(style) {}

cv::Scalar BevRenderer::trackColour(std::uint32_t id) {
  // Golden-ratio steps around the hue circle keep consecutive ids far apart.
  const double hue = std::fmod(id * 0.618033988749895, 1.0) * 180.0;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 200, 255));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

cv::Point2f BevRenderer::toPixel(const Eigen::Vector2d& world) const {
  // Into the ego frame (x forward, y left), then forward is up and left is left.
  const Eigen::Vector2d d = world - centre_;
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  const double forward = c * d.x() + s * d.y();
  const double left = -s * d.x() + c * d.y();
  return {static_cast<float>(style_.width_px / 2.0 - left / style_.metres_per_pixel),
          static_cast<float>(style_.height_px / 2.0 - forward / style_.metres_per_pixel)};
}

void BevRenderer::drawBox(cv::Mat& image, const BevBox& box, const cv::Scalar& colour,
                          int thickness) const {
  const Box3D& b = box.box;
  const Eigen::Vector2d centre = b.center.head<2>();
  const Eigen::Vector2d along(std::cos(b.yaw), std::sin(b.yaw));
  const Eigen::Vector2d across(-along.y(), along.x());
  const std::array<Eigen::Vector2d, 4> corners = {
      centre + along * b.length / 2 + across * b.width / 2,
      centre + along * b.length / 2 - across * b.width / 2,
      centre - along * b.length / 2 - across * b.width / 2,
      centre - along * b.length / 2 + across * b.width / 2};
  std::vector<cv::Point> polygon;
  for (const Eigen::Vector2d& corner : corners) polygon.push_back(toPixel(corner));
  cv::polylines(image, polygon, true, colour, thickness, cv::LINE_AA);
  // Heading tick from the centre to the front edge.
  cv::line(image, toPixel(centre), toPixel(centre + along * b.length / 2), colour, thickness,
           cv::LINE_AA);
}

void BevRenderer::drawRings(cv::Mat& image) const {
  const cv::Point centre(style_.width_px / 2, style_.height_px / 2);
  const double max_range =
      std::hypot(style_.width_px, style_.height_px) * style_.metres_per_pixel / 2;
  for (double r = kRingSpacing; r < max_range; r += kRingSpacing) {
    cv::circle(image, centre, static_cast<int>(r / style_.metres_per_pixel), kRing, 1, cv::LINE_AA);
  }
  // The ego as a small triangle pointing forward (up).
  const std::vector<cv::Point> ego = {centre + cv::Point(0, -10), centre + cv::Point(-6, 6),
                                      centre + cv::Point(6, 6)};
  cv::fillConvexPoly(image, ego, kText, cv::LINE_AA);
}

void BevRenderer::drawLegend(cv::Mat& image, const BevFrame& frame) const {
  const auto text = [&](const std::string& s, int row, const cv::Scalar& colour) {
    cv::putText(image, s, {10, 22 + 20 * row}, cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1,
                cv::LINE_AA);
  };
  if (!frame.caption.empty()) text(frame.caption, 0, kText);
  text("detections " + std::to_string(frame.detections.size()), 1, kDetection);
  text("tracks " + std::to_string(frame.tracks.size()), 2, trackColour(1));
  if (!frame.ground_truth.empty())
    text("ground truth " + std::to_string(frame.ground_truth.size()), 3, kGroundTruth);
  text(std::to_string(static_cast<int>(kRingSpacing)) + " m rings", 4,
       kRing + cv::Scalar(60, 60, 60));
}

void BevRenderer::updateTrails(const BevFrame& frame) {
  std::unordered_set<std::uint32_t> present;
  for (const BevBox& track : frame.tracks) {
    present.insert(track.id);
    std::deque<Eigen::Vector2d>& trail = trails_[track.id];
    trail.push_back(track.box.center.head<2>());
    while (trail.size() > style_.trail_length) trail.pop_front();
  }
  for (auto it = trails_.begin(); it != trails_.end();) {
    it = present.count(it->first) ? std::next(it)
                                  : trails_.erase(it);  // ended tracks leave no trail
  }
}

cv::Mat BevRenderer::render(const BevFrame& frame) {
  centre_ = frame.ego_position;
  yaw_ = frame.ego_yaw;
  updateTrails(frame);
  cv::Mat image(style_.height_px, style_.width_px, CV_8UC3, kBackground);
  drawRings(image);
  for (const BevBox& box : frame.ground_truth) drawBox(image, box, kGroundTruth, 1);
  for (const BevBox& box : frame.detections) drawBox(image, box, kDetection, 1);
  for (const BevBox& track : frame.tracks) {
    const cv::Scalar colour = trackColour(track.id);
    const std::deque<Eigen::Vector2d>& trail = trails_.at(track.id);
    for (std::size_t k = 1; k < trail.size(); ++k) {
      cv::line(image, toPixel(trail[k - 1]), toPixel(trail[k]), colour, 1, cv::LINE_AA);
    }
    drawBox(image, track, colour, 2);
    cv::putText(image, std::to_string(track.id),
                toPixel(track.box.center.head<2>()) + cv::Point2f(6, -6), cv::FONT_HERSHEY_SIMPLEX,
                0.4, colour, 1, cv::LINE_AA);
  }
  drawLegend(image, frame);
  return image;
}

}  // namespace ogr3mot
