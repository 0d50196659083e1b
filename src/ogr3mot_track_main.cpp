// ogr3mot_track: the offline tracker. Sequence files in, one nuScenes tracking results JSON out,
// scenes tracked in parallel, per-stage timing at the end (the stages of the paper's Table 4).
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/command_line.h"
#include "ogr3mot/pipeline_classifier.h"
#include "ogr3mot/pipeline_config.h"
#include "ogr3mot/sequence_io.h"
#include "ogr3mot/tracker.h"
#include "ogr3mot/tracking_results_writer.h"

namespace fs = std::filesystem;
using namespace ogr3mot;

namespace {

constexpr const char* kUsage =
    R"(usage: ogr3mot_track --config FILE --output FILE [options] INPUT...

Tracks every scene of the given sequence files (or folders of *.json sequence files) online and
writes one nuScenes tracking results JSON with every sample of every scene.

  --config FILE       pipeline YAML (config/tracker.yaml documents every key)
  --output FILE       nuScenes tracking results JSON to write
  --classifier NAME   heuristic | oracle | nmp (overrides the config's 'classifier'; oracle reads
                      the ground-truth ids in the sequence files)
  --model FILE        TorchScript model for nmp (overrides the config's 'model_path')
  --device NAME       cuda | cpu for nmp (overrides the config's 'device')
  --jobs N            scenes tracked in parallel (default: number of cores)
  --timing FILE       also write the per-stage timing summary as JSON (ms per frame: mean,
                      p50 and p99 of each stage and of the complete step)
  --quiet             no progress line
  --help              this text
)";

struct Options {
  std::string config;
  std::string output;
  std::string classifier;
  std::string timing;
  std::string model;
  std::string device;
  unsigned jobs = std::max(1U, std::thread::hardware_concurrency());
  bool quiet = false;
  std::vector<std::string> inputs;
};

Options parseOptions(int argc, char** argv) {
  Options options;
  cli::CommandLine line("ogr3mot_track", kUsage, argc, argv);
  while (line.next()) {
    const std::string& arg = line.arg();
    if (arg == "--config") {
      options.config = line.value();
    } else if (arg == "--output") {
      options.output = line.value();
    } else if (arg == "--classifier") {
      options.classifier = line.value();
    } else if (arg == "--model") {
      options.model = line.value();
    } else if (arg == "--device") {
      options.device = line.value();
    } else if (arg == "--timing") {
      options.timing = line.value();
    } else if (arg == "--jobs") {
      const double jobs = line.number();
      if (!(jobs >= 1 && jobs <= 1024 && jobs == std::floor(jobs))) {
        line.fail("--jobs must be a whole number from 1 to 1024");
      }
      options.jobs = static_cast<unsigned>(jobs);
    } else if (arg == "--quiet") {
      options.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      line.fail("unknown option " + arg);
    } else {
      options.inputs.push_back(arg);
    }
  }
  if (options.config.empty()) line.fail("--config is required");
  if (options.output.empty()) line.fail("--output is required");
  if (options.inputs.empty()) line.fail("no input sequence files");
  return options;
}

std::vector<std::string> sequenceFiles(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    if (fs::is_directory(input)) {
      std::vector<std::string> in_dir;
      for (const auto& entry : fs::directory_iterator(input)) {
        if (entry.path().extension() == ".json") in_dir.push_back(entry.path().string());
      }
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::exists(input)) {
      files.push_back(input);
    } else {
      throw std::runtime_error(input + ": no such file or folder");
    }
  }
  return files;
}

// Seconds one frame spent in graph generation, classification and post-processing.
using FrameStageTimes = std::array<double, 3>;

struct SceneResult {
  std::string scene;
  std::vector<std::string> sample_tokens;
  std::vector<std::vector<Track>> tracks;  // per sample
  StageTimes times;
  std::vector<FrameStageTimes> frame_times;  // per sample, for the percentiles
  TrackerCounters counters;
  std::string error;
};

SceneResult trackScene(const std::string& file, const PipelineConfig& config, LogSink& log) {
  SceneResult result;
  try {
    const Sequence sequence = readSequence(file);
    result.scene = sequence.scene;
    PipelineConfig scene_config = config;
    if (!sequence.detector_has_velocity) scene_config.tracker.graph.use_velocity = false;
    Tracker tracker(scene_config.tracker, makePipelineClassifier(scene_config, log), log);
    for (const SequenceFrame& frame : sequence.frames) {
      const StageTimes before = tracker.stageTimes();
      tracker.step(frame.frame);
      const StageTimes& after = tracker.stageTimes();
      result.frame_times.push_back({after.graph_build - before.graph_build,
                                    after.classify - before.classify,
                                    after.update - before.update});
      result.sample_tokens.push_back(frame.sample_token);
      result.tracks.push_back(tracker.tracks());
    }
    result.times = tracker.stageTimes();
    result.counters = tracker.counters();
  } catch (const std::exception& error) {
    result.error = error.what();
  }
  return result;
}

// Nearest-rank percentile of per-frame times, in ms (0 without frames).
double percentileMs(std::vector<double> seconds, double percent) {
  if (seconds.empty()) return 0.0;
  const auto rank =
      static_cast<std::size_t>(std::ceil(percent / 100.0 * static_cast<double>(seconds.size())));
  const std::size_t index = std::clamp<std::size_t>(rank, 1, seconds.size()) - 1;
  std::nth_element(seconds.begin(), seconds.begin() + static_cast<std::ptrdiff_t>(index),
                   seconds.end());
  return 1000.0 * seconds[index];
}

// p50 and p99 of each stage and of the complete step, over every frame of every scene.
nlohmann::json stagePercentiles(const std::vector<SceneResult>& results) {
  const std::array<const char*, 4> names = {"graph_build", "classify", "update", "complete"};
  std::array<std::vector<double>, 4> samples;
  for (const SceneResult& r : results) {
    for (const FrameStageTimes& frame : r.frame_times) {
      for (std::size_t stage = 0; stage < frame.size(); ++stage)
        samples[stage].push_back(frame[stage]);
      samples[3].push_back(frame[0] + frame[1] + frame[2]);
    }
  }
  nlohmann::json percentiles;
  for (std::size_t stage = 0; stage < names.size(); ++stage) {
    percentiles[std::string(names[stage]) + "_ms_p50"] = percentileMs(samples[stage], 50.0);
    percentiles[std::string(names[stage]) + "_ms_p99"] = percentileMs(samples[stage], 99.0);
  }
  return percentiles;
}

void printTiming(const std::vector<SceneResult>& results, double wall_s, const Options& options) {
  StageTimes total;
  std::uint64_t rejected = 0;
  std::uint64_t without_velocity = 0;
  std::uint64_t births_refused = 0;
  for (const SceneResult& r : results) {
    total.graph_build += r.times.graph_build;
    total.classify += r.times.classify;
    total.update += r.times.update;
    total.frames += r.times.frames;
    total.detection_nodes += r.times.detection_nodes;
    total.track_nodes += r.times.track_nodes;
    total.detection_edges += r.times.detection_edges;
    total.track_edges += r.times.track_edges;
    rejected += r.counters.detections.total();
    without_velocity += r.counters.detections_without_velocity;
    births_refused += r.counters.births_over_budget;
  }
  const double frames = std::max<double>(1.0, static_cast<double>(total.frames));
  const auto ms = [&](double seconds) { return 1000.0 * seconds / frames; };
  const double complete = total.graph_build + total.classify + total.update;
  const auto per_frame = [&](std::uint64_t count) { return static_cast<double>(count) / frames; };
  std::cerr << std::fixed << std::setprecision(3) << "\nper-frame time over " << total.frames
            << " frames (" << results.size() << " scenes, one core per scene)\n"
            << "  stage              ms/frame\n"
            << "  graph generation   " << ms(total.graph_build) << "\n"
            << "  classification     " << ms(total.classify) << "\n"
            << "  post-processing    " << ms(total.update) << "\n"
            << "  complete           " << ms(complete) << "\n"
            << std::setprecision(1) << "graph per frame: " << per_frame(total.detection_nodes)
            << " detection nodes, " << per_frame(total.track_nodes) << " track nodes, "
            << per_frame(total.detection_edges) << " detection edges, "
            << per_frame(total.track_edges) << " track edges\n"
            << std::setprecision(3) << "wall time " << wall_s << " s, detections rejected "
            << rejected << ", detections without velocity (config uses velocity) "
            << without_velocity << ", births over budget " << births_refused << "\n";
  if (!options.timing.empty()) {
    nlohmann::json timing = {
        {"frames", total.frames},
        {"scenes", results.size()},
        {"graph_build_ms_per_frame", ms(total.graph_build)},
        {"classify_ms_per_frame", ms(total.classify)},
        {"update_ms_per_frame", ms(total.update)},
        {"complete_ms_per_frame", ms(complete)},
        {"detection_nodes_per_frame", per_frame(total.detection_nodes)},
        {"track_nodes_per_frame", per_frame(total.track_nodes)},
        {"detection_edges_per_frame", per_frame(total.detection_edges)},
        {"track_edges_per_frame", per_frame(total.track_edges)},
        {"wall_s", wall_s},
        {"rejected_detections", rejected},
        {"births_over_budget", births_refused},
    };
    timing.update(stagePercentiles(results));
    std::ofstream out(options.timing);
    out << timing.dump(2) << '\n';
    if (!out) throw std::runtime_error(options.timing + ": cannot write the timing summary");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  try {
    PipelineConfig config = loadPipelineConfig(options.config);
    if (!options.classifier.empty()) config.classifier = options.classifier;
    if (!options.model.empty()) config.model_path = options.model;
    if (!options.device.empty()) config.device = options.device;
    StderrLogSink log(LogLevel::kWarn);
    makePipelineClassifier(config, log);  // fail on a bad classifier or model before any work
    const std::vector<std::string> files = sequenceFiles(options.inputs);
    TrackingResultsWriter writer(options.output);  // an unwritable output fails before any work

    std::vector<SceneResult> results(files.size());
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::mutex progress_mutex;
    const auto start = std::chrono::steady_clock::now();
    const auto worker = [&] {
      for (std::size_t i = next++; i < files.size(); i = next++) {
        results[i] = trackScene(files[i], config, log);
        const std::size_t finished = ++done;
        if (!options.quiet) {
          const std::lock_guard<std::mutex> lock(progress_mutex);
          std::cerr << "\r[ogr3mot_track] " << finished << "/" << files.size() << " scenes"
                    << std::flush;
        }
      }
    };
    std::vector<std::thread> workers;
    for (unsigned j = 0; j < std::min<std::size_t>(options.jobs, files.size()); ++j) {
      workers.emplace_back(worker);
    }
    for (std::thread& t : workers) t.join();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    int failed = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (!results[i].error.empty()) {
        std::cerr << "\nogr3mot_track: " << results[i].error << '\n';
        ++failed;
        continue;
      }
      for (std::size_t s = 0; s < results[i].sample_tokens.size(); ++s) {
        writer.addSample(results[i].sample_tokens[s], results[i].scene, results[i].tracks[s]);
      }
    }
    writer.close();
    printTiming(results, wall_s, options);
    std::cerr << "wrote " << writer.samplesWritten() << " samples to " << options.output;
    if (writer.boxesDropped() > 0)
      std::cerr << " (" << writer.boxesDropped() << " boxes over the 500 limit)";
    std::cerr << '\n';
    if (failed > 0) {
      std::cerr << "ogr3mot_track: " << failed << " of " << files.size() << " scenes failed\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "ogr3mot_track: " << error.what() << '\n';
    return 1;
  }
}
