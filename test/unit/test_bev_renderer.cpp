// The bird's-eye renderer (BevImageNodelet, ogr3mot_bev) and the tracking-results reader it
// draws from: tracks land where the view puts them, in their id's colour, with trails that end
// with the track; results written by the CLI's writer read back as the same tracks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ogr3mot/bev_renderer.h"
#include "ogr3mot/tracking_results_reader.h"
#include "ogr3mot/tracking_results_writer.h"

using namespace ogr3mot;

namespace {

BevBox car(double x, double y, std::uint32_t id) {
  BevBox box;
  box.box.center = {x, y, 0.0};
  box.box.length = 4.0;
  box.box.width = 2.0;
  box.box.height = 1.5;
  box.id = id;
  return box;
}

// Pixels of the colour or of its anti-aliased blend with the background (bg + a (colour - bg)).
int pixelsOfColour(const cv::Mat& image, const cv::Scalar& colour) {
  const cv::Vec3b background = image.at<cv::Vec3b>(image.rows - 1, image.cols / 2);
  int strongest = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(colour[k] - background[k]) > std::abs(colour[strongest] - background[strongest]))
      strongest = k;
  }
  int count = 0;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b p = image.at<cv::Vec3b>(r, c);
      const double a =
          (p[strongest] - background[strongest]) / (colour[strongest] - background[strongest]);
      bool blend = a > 0.3 && a <= 1.01;
      for (int k = 0; k < 3 && blend; ++k)
        blend = std::abs(p[k] - (background[k] + a * (colour[k] - background[k]))) < 12;
      count += blend;
    }
  }
  return count;
}

}  // namespace

TEST(BevRenderer, TrackIsDrawnAheadOfTheEgoInItsColour) {
  BevStyle style;
  style.width_px = style.height_px = 200;
  style.metres_per_pixel = 0.5;  // 50 m across
  BevRenderer renderer(style);
  BevFrame frame;
  frame.ego_yaw = M_PI / 2;            // heading along world +y ...
  frame.tracks = {car(0.0, 20.0, 7)};  // ... so this track is 20 m straight ahead
  const cv::Mat image = renderer.render(frame);
  ASSERT_EQ(image.rows, 200);
  const cv::Scalar colour = BevRenderer::trackColour(7);
  // Ahead = up: the track's outline sits in the column of the ego, 40 px above the centre.
  EXPECT_GT(pixelsOfColour(image(cv::Rect(90, 50, 20, 20)), colour), 5);
  EXPECT_EQ(pixelsOfColour(image.rowRange(100, 200), colour), 0);  // nothing behind the ego
  EXPECT_NE(BevRenderer::trackColour(7), BevRenderer::trackColour(8));
}

TEST(BevRenderer, TrailsGrowWithTheTrackAndVanishWithIt) {
  BevStyle style;
  style.width_px = style.height_px = 200;
  style.metres_per_pixel = 0.5;
  BevRenderer renderer(style);
  BevFrame frame;
  const cv::Scalar colour = BevRenderer::trackColour(3);
  frame.tracks = {car(-20.0, 0.0, 3)};
  const int alone = pixelsOfColour(renderer.render(frame), colour);
  for (int k = 1; k <= 8; ++k) {
    frame.tracks = {car(-20.0 + 4.0 * k, 0.0, 3)};
    renderer.render(frame);
  }
  frame.tracks = {car(16.0, 0.0, 3)};
  const int with_trail = pixelsOfColour(renderer.render(frame), colour);
  EXPECT_GT(with_trail, alone + 40);  // 36 m of trail at 2 px per metre
  frame.tracks.clear();
  renderer.render(frame);              // the track ended
  frame.tracks = {car(16.0, 0.0, 3)};  // an id seen again starts without the old trail
  EXPECT_LT(pixelsOfColour(renderer.render(frame), colour), with_trail - 40);
}

TEST(TrackingResultsReader, ReadsBackWhatTheWriterWrote) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "ogr3mot_results_roundtrip.json").string();
  Track track;
  track.id = 42;
  track.box.center = {1.0, 2.0, 0.5};
  track.box.width = 1.8;
  track.box.length = 4.4;
  track.box.height = 1.5;
  track.box.yaw = 2.5;
  track.object_class = ObjectClass::kTruck;
  track.tracking_score = 0.75;
  track.confirmed = false;
  {
    TrackingResultsWriter writer(path);
    writer.addSample("token-a", "scene-1", {track});
    writer.addSample("token-b", "scene-1", {});
  }
  const auto results = readTrackingResults(path);
  ASSERT_EQ(results.size(), 2u);
  ASSERT_EQ(results.at("token-a").size(), 1u);
  const Track& read = results.at("token-a")[0];
  EXPECT_EQ(read.id, 42u);  // "scene-1_42"
  EXPECT_EQ(read.object_class, ObjectClass::kTruck);
  EXPECT_NEAR(read.box.yaw, 2.5, 1e-9);
  EXPECT_NEAR(read.box.length, 4.4, 1e-12);
  EXPECT_FALSE(read.confirmed);
  EXPECT_TRUE(results.at("token-b").empty());
  EXPECT_THROW(readTrackingResults(path + ".missing"), TrackingResultsError);
}
