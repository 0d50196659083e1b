// ogr3mot_bev: bird's-eye views of a sequence file (detections, ground truth) and tracking
// results (tracks with ids and trails): one PNG, a PNG per frame, or a video.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "cli/command_line.h"
#include "ogr3mot/bev_renderer.h"
#include "ogr3mot/sequence_io.h"
#include "ogr3mot/tracking_results_reader.h"

namespace fs = std::filesystem;
using namespace ogr3mot;

namespace {

constexpr const char* kUsage = R"(usage: ogr3mot_bev --sequence FILE --output PATH [options]

  --sequence FILE   sequence file (docs/data_format.md): detections, ego poses, ground truth
  --results FILE    nuScenes tracking results JSON (e.g. from ogr3mot_track); without it, no tracks
                    (its confirmed boxes: what the tracker nodelet publishes by default)
  --output PATH     *.png: one frame (see --frame); *.mp4 or *.avi: a video of all frames;
                    anything else: a folder of frame-NNNN.png
  --frame K         frame index for a PNG (default: the last; earlier frames draw the trails)
  --size PX         image width and height (default 800)
  --range M         metres from the centre to the image edge (default 50)
  --fps N           video frame rate (default: the sequence's)
  --no-ground-truth leave the ground truth out
)";

struct Options {
  std::string sequence, results, output;
  long frame = -1;
  int size = 800;
  double range = 50.0;
  double fps = 0.0;
  bool ground_truth = true;
};

Options parseOptions(int argc, char** argv) {
  Options o;
  cli::CommandLine line("ogr3mot_bev", kUsage, argc, argv);
  while (line.next()) {
    const std::string& arg = line.arg();
    if (arg == "--sequence") {
      o.sequence = line.value();
    } else if (arg == "--results") {
      o.results = line.value();
    } else if (arg == "--output") {
      o.output = line.value();
    } else if (arg == "--frame") {
      o.frame = static_cast<long>(line.number());
    } else if (arg == "--size") {
      o.size = static_cast<int>(line.number());
    } else if (arg == "--range") {
      o.range = line.number();
    } else if (arg == "--fps") {
      o.fps = line.number();
    } else if (arg == "--no-ground-truth") {
      o.ground_truth = false;
    } else {
      line.fail("unknown option " + arg);
    }
  }
  if (o.sequence.empty() || o.output.empty()) line.fail("--sequence and --output are required");
  if (o.size < 64 || o.range <= 0.0) line.fail("--size must be >= 64 and --range positive");
  return o;
}

BevFrame bevFrame(const Sequence& sequence, std::size_t k, const std::vector<Track>* tracks,
                  bool ground_truth) {
  const SequenceFrame& f = sequence.frames[k];
  BevFrame out;
  out.ego_position = f.frame.ego_pose.translation().head<2>();
  const Eigen::Matrix3d rotation = f.frame.ego_pose.rotation();
  out.ego_yaw = std::atan2(rotation(1, 0), rotation(0, 0));
  for (const Detection& d : f.frame.detections)
    out.detections.push_back({d.box, d.object_class, 0});
  if (tracks != nullptr) {
    for (const Track& t : *tracks) {
      if (t.confirmed) out.tracks.push_back({t.box, t.object_class, t.id});
    }
  }
  if (ground_truth) {
    for (const GroundTruthBox& g : f.ground_truth)
      out.ground_truth.push_back({g.box, g.object_class, 0});
  }
  char caption[160];
  std::snprintf(caption, sizeof caption, "%s  frame %zu/%zu  t = %.1f s", sequence.scene.c_str(),
                k + 1, sequence.frames.size(),
                f.frame.timestamp - sequence.frames.front().frame.timestamp);
  out.caption = caption;
  return out;
}

double frameRate(const Sequence& sequence) {
  if (sequence.frames.size() < 2) return 2.0;
  const double span =
      sequence.frames.back().frame.timestamp - sequence.frames.front().frame.timestamp;
  return span > 0.0 ? (sequence.frames.size() - 1) / span : 2.0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  try {
    const Sequence sequence = readSequence(options.sequence);
    if (sequence.frames.empty()) throw std::runtime_error(options.sequence + ": no frames");
    std::unordered_map<std::string, std::vector<Track>> results;
    if (!options.results.empty()) results = readTrackingResults(options.results);
    BevStyle style;
    style.width_px = style.height_px = options.size;
    style.metres_per_pixel = options.range / (options.size / 2.0);
    BevRenderer renderer(style);

    const std::string extension = fs::path(options.output).extension().string();
    const std::size_t last =
        options.frame < 0 ? sequence.frames.size() - 1 : static_cast<std::size_t>(options.frame);
    if (last >= sequence.frames.size())
      throw std::runtime_error("--frame beyond the sequence's frames");
    cv::VideoWriter video;
    if (extension == ".mp4" || extension == ".avi") {
      const int fourcc = extension == ".mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                                             : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
      const double fps = options.fps > 0.0 ? options.fps : frameRate(sequence);
      if (!video.open(options.output, fourcc, fps, {options.size, options.size})) {
        throw std::runtime_error(options.output + ": this OpenCV cannot write such a video");
      }
    } else if (extension != ".png") {
      fs::create_directories(options.output);
    }
    const std::size_t end = extension == ".png" ? last + 1 : sequence.frames.size();
    for (std::size_t k = 0; k < end; ++k) {
      const auto found = results.find(sequence.frames[k].sample_token);
      const std::vector<Track>* tracks = found == results.end() ? nullptr : &found->second;
      const cv::Mat image = renderer.render(bevFrame(sequence, k, tracks, options.ground_truth));
      if (video.isOpened()) {
        video.write(image);
      } else if (extension != ".png") {
        char name[32];
        std::snprintf(name, sizeof name, "frame-%04zu.png", k);
        cv::imwrite((fs::path(options.output) / name).string(), image);
      } else if (k == last && !cv::imwrite(options.output, image)) {
        throw std::runtime_error(options.output + ": cannot write the image");
      }
    }
    std::cout << "wrote " << options.output << " (" << end << " frames rendered)\n";
  } catch (const std::exception& error) {
    std::cerr << "ogr3mot_bev: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
