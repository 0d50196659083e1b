#include "ogr3mot/sequence_io.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <unordered_map>

namespace ogr3mot {

namespace {

using nlohmann::json;

// Reads typed fields of one record and reports problems as "<file>: <record>: <problem>".
class RecordReader {
 public:
  RecordReader(const std::string& file, std::string record, const json& value)
      : file_(file), record_(std::move(record)), value_(value) {
    if (!value_.is_object()) fail("must be an object");
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw SequenceFormatError(file_ + ": " + record_ + ": " + problem);
  }
  bool has(const char* key) const { return value_.contains(key) && !value_.at(key).is_null(); }
  const json& field(const char* key) const {
    if (!value_.contains(key)) fail(std::string("missing field '") + key + "'");
    return value_.at(key);
  }
  double number(const char* key) const {
    const json& v = field(key);
    if (!v.is_number()) fail(std::string("'") + key + "' must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(std::string("'") + key + "' must be finite");
    return x;
  }
  std::string text(const char* key) const {
    const json& v = field(key);
    if (!v.is_string()) fail(std::string("'") + key + "' must be a string");
    return v.get<std::string>();
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const char* key) const {
    const json& v = field(key);
    if (!v.is_array() || v.size() != N) {
      fail(std::string("'") + key + "' must be a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> out;
    for (int k = 0; k < N; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>())) {
        fail(std::string("'") + key + "' must hold finite numbers");
      }
      out(k) = v[k].get<double>();
    }
    return out;
  }
  ObjectClass objectClass(const char* key) const {
    const std::string name = text(key);
    const std::optional<ObjectClass> object_class = classFromName(name);
    if (!object_class) {
      fail("unknown class '" + name +
           "' (expected one of bicycle, bus, car, motorcycle, pedestrian, trailer, truck)");
    }
    return *object_class;
  }
  Box3D box() const {
    Box3D box;
    box.center = vector<3>("translation");
    const Eigen::Vector3d size = vector<3>("size");
    if ((size.array() <= 0.0).any()) fail("'size' must be positive (width, length, height)");
    box.width = size(0);
    box.length = size(1);
    box.height = size(2);
    box.yaw = number("yaw");
    return box;
  }
  const std::string& record() const { return record_; }

 private:
  const std::string& file_;
  std::string record_;
  const json& value_;
};

Eigen::Isometry3d readPose(const std::string& path, const RecordReader& frame) {
  const RecordReader reader(path, frame.record() + ".ego_pose", frame.field("ego_pose"));
  const Eigen::Vector3d translation = reader.vector<3>("translation");
  const Eigen::Vector4d wxyz = reader.vector<4>("rotation");
  Eigen::Quaterniond rotation(wxyz(0), wxyz(1), wxyz(2), wxyz(3));
  if (rotation.norm() < 1e-9) reader.fail("'rotation' must be a unit quaternion (w, x, y, z)");
  rotation.normalize();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = rotation.toRotationMatrix();
  out.translation() = translation;
  return out;
}

json boxJson(const Box3D& box) {
  return {{"translation", {box.center.x(), box.center.y(), box.center.z()}},
          {"size", {box.width, box.length, box.height}},
          {"yaw", box.yaw}};
}

}  // namespace

Sequence readSequence(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SequenceFormatError(path + ": cannot open the sequence file");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::exception& error) {  // syntax, and numbers beyond double (out_of_range)
    throw SequenceFormatError(path + ": not valid JSON: " + error.what());
  }
  const RecordReader top(path, "top level", root);
  if (top.text("format") != "ogr3mot-sequence") top.fail("'format' must be 'ogr3mot-sequence'");
  if (top.number("version") != kSequenceFormatVersion) {
    top.fail("unsupported 'version' (this reader knows version " +
             std::to_string(kSequenceFormatVersion) + ")");
  }
  Sequence sequence;
  sequence.scene = top.text("scene");
  const RecordReader detector(path, "detector", top.field("detector"));
  sequence.detector = detector.text("name");
  const json& has_velocity = detector.field("has_velocity");
  if (!has_velocity.is_boolean()) detector.fail("'has_velocity' must be true or false");
  sequence.detector_has_velocity = has_velocity.get<bool>();

  std::unordered_map<std::string, std::int64_t> instance_index;
  const auto instanceId = [&](const std::string& name) {
    const auto [it, added] =
        instance_index.emplace(name, static_cast<std::int64_t>(sequence.instances.size()));
    if (added) sequence.instances.push_back(name);
    return it->second;
  };

  const json& frames = top.field("frames");
  if (!frames.is_array()) top.fail("'frames' must be a list");
  sequence.frames.reserve(frames.size());
  double last_timestamp = -std::numeric_limits<double>::infinity();
  std::set<std::string> sample_tokens;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const RecordReader frame_reader(path, "frames[" + std::to_string(f) + "]", frames[f]);
    SequenceFrame frame;
    frame.sample_token = frame_reader.text("sample_token");
    if (!sample_tokens.insert(frame.sample_token).second) {
      frame_reader.fail("sample_token '" + frame.sample_token + "' appears twice");
    }
    frame.frame.timestamp = frame_reader.number("timestamp");
    if (frame.frame.timestamp <= last_timestamp) frame_reader.fail("timestamps must increase");
    last_timestamp = frame.frame.timestamp;
    frame.frame.ego_pose = readPose(path, frame_reader);

    const json& detections = frame_reader.field("detections");
    if (!detections.is_array()) frame_reader.fail("'detections' must be a list");
    frame.frame.detections.reserve(detections.size());
    for (std::size_t d = 0; d < detections.size(); ++d) {
      const RecordReader reader(
          path, frame_reader.record() + ".detections[" + std::to_string(d) + "]", detections[d]);
      Detection detection;
      detection.box = reader.box();
      detection.object_class = reader.objectClass("class");
      detection.score = reader.number("score");
      if (detection.score < 0.0 || detection.score > 1.0) reader.fail("'score' must be in [0, 1]");
      if (reader.has("velocity")) {
        detection.velocity = reader.vector<2>("velocity");
        detection.has_velocity = true;
      }
      if (reader.has("gt_instance"))
        detection.gt_instance_id = instanceId(reader.text("gt_instance"));
      frame.frame.detections.push_back(detection);
    }
    if (frame_reader.has("ground_truth")) {
      const json& truth = frame_reader.field("ground_truth");
      if (!truth.is_array()) frame_reader.fail("'ground_truth' must be a list");
      for (std::size_t g = 0; g < truth.size(); ++g) {
        const RecordReader reader(
            path, frame_reader.record() + ".ground_truth[" + std::to_string(g) + "]", truth[g]);
        GroundTruthBox box;
        box.instance = reader.text("instance");
        instanceId(box.instance);
        box.box = reader.box();
        box.object_class = reader.objectClass("class");
        if (reader.has("velocity")) box.velocity = reader.vector<2>("velocity");
        frame.ground_truth.push_back(box);
      }
    }
    sequence.frames.push_back(std::move(frame));
  }
  return sequence;
}

void writeSequence(const Sequence& sequence, const std::string& path) {
  json frames = json::array();
  for (const SequenceFrame& frame : sequence.frames) {
    const Eigen::Quaterniond q(frame.frame.ego_pose.linear());
    const Eigen::Vector3d t = frame.frame.ego_pose.translation();
    json detections = json::array();
    for (const Detection& detection : frame.frame.detections) {
      json record = boxJson(detection.box);
      record["class"] = std::string(className(detection.object_class));
      record["score"] = detection.score;
      record["velocity"] = detection.has_velocity
                               ? json{detection.velocity.x(), detection.velocity.y()}
                               : json(nullptr);
      record["gt_instance"] =
          detection.gt_instance_id
              ? json(sequence.instances.at(static_cast<std::size_t>(*detection.gt_instance_id)))
              : json(nullptr);
      detections.push_back(std::move(record));
    }
    json truth = json::array();
    for (const GroundTruthBox& box : frame.ground_truth) {
      json record = boxJson(box.box);
      record["instance"] = box.instance;
      record["class"] = std::string(className(box.object_class));
      record["velocity"] = {box.velocity.x(), box.velocity.y()};
      truth.push_back(std::move(record));
    }
    frames.push_back(
        {{"sample_token", frame.sample_token},
         {"timestamp", frame.frame.timestamp},
         {"ego_pose",
          {{"translation", {t.x(), t.y(), t.z()}}, {"rotation", {q.w(), q.x(), q.y(), q.z()}}}},
         {"detections", std::move(detections)},
         {"ground_truth", std::move(truth)}});
  }
  const json root = {
      {"format", "ogr3mot-sequence"},
      {"version", kSequenceFormatVersion},
      {"scene", sequence.scene},
      {"detector", {{"name", sequence.detector}, {"has_velocity", sequence.detector_has_velocity}}},
      {"frames", std::move(frames)}};
  std::ofstream out(path);
  if (!out) throw SequenceFormatError(path + ": cannot write the sequence file");
  out << root.dump();
}

}  // namespace ogr3mot
