#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ogr3mot/sequence_io.h"
#include "ogr3mot/tracking_results_writer.h"
#include "test_helpers.h"

using namespace ogr3mot;

namespace {
std::string tempPath(const std::string& name) {
  return std::string(OGR3MOT_TEST_BINARY_DIR) + "/" + name;
}

Sequence smallSequence() {
  Sequence sequence;
  sequence.scene = "scene-x";
  sequence.detector = "unit-test";
  sequence.detector_has_velocity = true;
  sequence.instances = {"obj-a", "obj-b"};
  for (int k = 0; k < 3; ++k) {
    SequenceFrame frame;
    frame.sample_token = "token-" + std::to_string(k);
    frame.frame.timestamp = 100.0 + 0.5 * k;
    frame.frame.ego_pose.translation() = Eigen::Vector3d(k, 2.0, 0.0);
    frame.frame.ego_pose.linear() =
        Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Detection a = test::makeDetection(1.0 + k, 2.0, ObjectClass::kBus, 0.75, 0);
    a.has_velocity = true;
    a.velocity = {2.0, -0.5};
    Detection b = test::makeDetection(-3.0, 4.0 + k, ObjectClass::kPedestrian, 0.25);
    b.box.yaw = -2.5;
    frame.frame.detections = {a, b};
    GroundTruthBox truth;
    truth.instance = "obj-b";
    truth.box = a.box;
    truth.object_class = ObjectClass::kBus;
    truth.velocity = {1.0, 1.0};
    frame.ground_truth = {truth};
    sequence.frames.push_back(frame);
  }
  return sequence;
}
}  // namespace

TEST(SequenceIo, WriteThenReadGivesTheSameSequence) {
  const Sequence original = smallSequence();
  const std::string path = tempPath("round_trip.json");
  writeSequence(original, path);
  const Sequence read = readSequence(path);
  EXPECT_EQ(read.scene, "scene-x");
  EXPECT_EQ(read.detector, "unit-test");
  EXPECT_TRUE(read.detector_has_velocity);
  ASSERT_EQ(read.frames.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const SequenceFrame& a = original.frames[k];
    const SequenceFrame& b = read.frames[k];
    EXPECT_EQ(a.sample_token, b.sample_token);
    EXPECT_DOUBLE_EQ(a.frame.timestamp, b.frame.timestamp);
    EXPECT_TRUE(a.frame.ego_pose.isApprox(b.frame.ego_pose, 1e-12));
    ASSERT_EQ(b.frame.detections.size(), 2u);
    for (std::size_t d = 0; d < 2; ++d) {
      const Detection& x = a.frame.detections[d];
      const Detection& y = b.frame.detections[d];
      EXPECT_TRUE(x.box.center.isApprox(y.box.center));
      EXPECT_DOUBLE_EQ(x.box.width, y.box.width);
      EXPECT_DOUBLE_EQ(x.box.length, y.box.length);
      EXPECT_DOUBLE_EQ(x.box.yaw, y.box.yaw);
      EXPECT_EQ(x.object_class, y.object_class);
      EXPECT_DOUBLE_EQ(x.score, y.score);
      EXPECT_EQ(x.has_velocity, y.has_velocity);
    }
    // Instance ids are re-numbered by first appearance; the names survive.
    const auto& id = b.frame.detections[0].gt_instance_id;
    ASSERT_TRUE(id.has_value());
    EXPECT_EQ(read.instances.at(static_cast<std::size_t>(*id)), "obj-a");
    EXPECT_FALSE(b.frame.detections[1].gt_instance_id.has_value());
    ASSERT_EQ(b.ground_truth.size(), 1u);
    EXPECT_EQ(b.ground_truth[0].instance, "obj-b");
  }
  std::remove(path.c_str());
}

TEST(SequenceIo, MissingFileAndBrokenJsonGiveClearErrors) {
  EXPECT_THROW(readSequence("/nonexistent/sequence.json"), SequenceFormatError);
  const std::string path = tempPath("broken.json");
  std::ofstream(path) << "{\"format\": ";
  try {
    readSequence(path);
    FAIL() << "expected SequenceFormatError";
  } catch (const SequenceFormatError& error) {
    EXPECT_NE(std::string(error.what()).find(path + ": not valid JSON"), std::string::npos);
  }
  // A number beyond double's range (found by fuzz_sequence_reader): nlohmann's out_of_range
  // escaped the reader and terminated the CLI.
  std::ofstream(path) << "{\"format\": 777e38888}";
  EXPECT_THROW(readSequence(path), SequenceFormatError);
  std::remove(path.c_str());
}

// A full disk (/dev/full: open succeeds, every write fails): close() says so; a writer left
// unclosed on an error path ends without throwing from its destructor (std::terminate before).
TEST(TrackingResultsWriter, AFailedWriteIsAnErrorAtCloseAndNeverEscapesTheDestructor) {
  {
    TrackingResultsWriter writer("/dev/full");
    writer.addSample("sample", "scene", {});
    EXPECT_THROW(writer.close(), std::runtime_error);
  }
  {
    TrackingResultsWriter unclosed("/dev/full");
    unclosed.addSample("sample", "scene", {});
  }  // the destructor ends the file: its failure must not terminate the program
}

TEST(TrackingResultsWriter, WritesEverySampleAndCapsBoxesByScore) {
  const std::string path = tempPath("results.json");
  {
    TrackingResultsWriter writer(path, 2);
    std::vector<Track> tracks(3);
    for (std::uint32_t i = 0; i < 3; ++i) {
      tracks[i].id = i + 1;
      tracks[i].box = test::makeDetection(i, 0).box;
      tracks[i].box.yaw = M_PI / 2;
      tracks[i].tracking_score = 0.1 * (i + 1);
    }
    tracks[1].confirmed = false;
    writer.addSample("empty-sample", "scene", {});
    writer.addSample("busy-sample", "scene", tracks);
    writer.close();
    EXPECT_EQ(writer.samplesWritten(), 2u);
    EXPECT_EQ(writer.boxesDropped(), 1u);
  }
  std::ifstream in(path);
  const nlohmann::json root = nlohmann::json::parse(in);
  EXPECT_FALSE(root["meta"]["use_camera"].get<bool>());
  EXPECT_TRUE(root["results"]["empty-sample"].empty());
  const auto& boxes = root["results"]["busy-sample"];
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[0]["tracking_id"], "scene_3");
  EXPECT_NEAR(boxes[0]["tracking_score"].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(boxes[0]["tracking_name"], "car");
  EXPECT_NEAR(boxes[0]["rotation"][0].get<double>(), std::cos(M_PI / 4), 1e-12);
  EXPECT_NEAR(boxes[0]["rotation"][3].get<double>(), std::sin(M_PI / 4), 1e-12);
  EXPECT_DOUBLE_EQ(boxes[0]["size"][1].get<double>(), 4.0);  // (width, length, height)
  EXPECT_TRUE(boxes[0]["confirmed"].get<bool>());
  EXPECT_FALSE(boxes[1]["confirmed"].get<bool>());
  std::remove(path.c_str());
}
