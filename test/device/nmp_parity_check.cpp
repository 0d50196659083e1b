// The C++ NmpClassifier on the CPU, on CUDA and on CUDA with CUDA graphs against the Python
// model's scores for the same graphs (a case file from make_parity_case.py), plus the classifier's
// time per graph (median and p99) on each. The CUDA-graph classifier is loaded on the main thread
// and runs on another (a nodelet's callback thread); the GPU memory it takes and its growth over
// 10,000 further frames are printed. Exit status 0 only when CUDA was used, every score agrees
// within 1e-5 (plus twice its run-to-run spread), every graph of the CUDA-graph run was replayed
// and the memory did not grow.
#include <c10/cuda/CUDACachingAllocator.h>
#include <cuda_runtime_api.h>
#include <torch/serialize.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "ogr3mot/nmp_classifier.h"

namespace {

using ogr3mot::GraphScores;
using ogr3mot::TrackingGraph;

std::vector<torch::Tensor> tensors(const c10::Dict<c10::IValue, c10::IValue>& dict,
                                   const std::string& key) {
  std::vector<torch::Tensor> out;
  for (const c10::IValue& value : dict.at(key).toListRef())
    out.push_back(value.toTensor().contiguous());
  return out;
}

template <typename T>
void fill(std::vector<T>& target, const torch::Tensor& source) {
  target.assign(source.data_ptr<T>(), source.data_ptr<T>() + source.numel());
}

double maxDifference(const std::vector<float>& got, const torch::Tensor& expected) {
  if (static_cast<std::int64_t>(got.size()) != expected.numel()) return 1e9;
  double worst = 0.0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    worst = std::max(worst, static_cast<double>(std::abs(got[k] - expected.data_ptr<float>()[k])));
  }
  return worst;
}

struct Timing {
  double median_ms;
  double p99_ms;
};

Timing timePerGraph(ogr3mot::NmpClassifier& classifier, const std::vector<TrackingGraph>& graphs) {
  GraphScores scores;
  std::vector<double> times;
  for (const TrackingGraph& graph : graphs) {
    const auto start = std::chrono::steady_clock::now();
    classifier.classify(graph, scores);  // ends with the copy of the scores to the host
    times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }
  std::sort(times.begin(), times.end());
  return {times[times.size() / 2], times[std::min(times.size() - 1, times.size() * 99 / 100)]};
}

// The largest difference between two passes of the classifier over the same graphs: 0 on the
// CPU; on CUDA, atomic segment sums add in a new order on every pass.
double runToRunSpread(ogr3mot::NmpClassifier& classifier,
                      const std::vector<TrackingGraph>& graphs) {
  double spread = 0.0;
  for (const TrackingGraph& graph : graphs) {
    const GraphScores first = classifier.classify(graph);
    const GraphScores second = classifier.classify(graph);
    spread = std::max({spread, maxDifference(first.detection, torch::tensor(second.detection)),
                       maxDifference(first.detection_edge, torch::tensor(second.detection_edge)),
                       maxDifference(first.track_edge, torch::tensor(second.track_edge))});
  }
  return spread;
}

// Parity against each reference the case holds, then timing; returns whether the classifier's
// own device agrees within 1e-5, widened by twice the classifier's run-to-run spread (the
// reference, computed the same way, has that spread too).
bool check(ogr3mot::NmpClassifier& classifier, const c10::Dict<c10::IValue, c10::IValue>& dict,
           const std::vector<TrackingGraph>& graphs, const std::string& label) {
  bool ok = true;
  const double spread = runToRunSpread(classifier, graphs);
  std::cout << label << ": run-to-run max |diff| = " << spread << "\n";
  for (const std::string reference : {"cpu", "cuda"}) {
    if (!dict.contains(reference + "/detection")) continue;
    double worst = 0.0;
    for (const std::string head : {"detection", "detection_edge", "track_edge"}) {
      const std::vector<torch::Tensor> expected = tensors(dict, reference + "/" + head);
      for (std::size_t g = 0; g < graphs.size(); ++g) {
        const GraphScores scores = classifier.classify(graphs[g]);
        const std::vector<float>& got = head == "detection"        ? scores.detection
                                        : head == "detection_edge" ? scores.detection_edge
                                                                   : scores.track_edge;
        worst = std::max(worst, maxDifference(got, expected[g]));
      }
    }
    std::cout << label << " vs Python on " << reference << ": max |diff| = " << worst << " over "
              << graphs.size() << " graphs\n";
    if (reference == (classifier.onCuda() ? std::string("cuda") : std::string("cpu")))
      ok = ok && worst <= 1e-5 + 2.0 * spread;
  }
  timePerGraph(classifier, graphs);  // warm-up pass
  const Timing timing = timePerGraph(classifier, graphs);
  std::cout << label << ": median " << timing.median_ms << " ms, p99 " << timing.p99_ms
            << " ms per graph (copy in, forward, scores back)\n";
  return ok;
}

// Device memory in use (all processes' allocations and the caching allocator's reserve).
double usedGpuMiB() {
  std::size_t free = 0;
  std::size_t total = 0;
  cudaMemGetInfo(&free, &total);
  return static_cast<double>(total - free) / (1 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: nmp_parity_check MODEL.pt CASE.pt WINDOW_FRAMES USE_VELOCITY(0|1)\n";
    return 2;
  }
  std::ifstream file(argv[2], std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(file)),
                                std::istreambuf_iterator<char>());
  const auto dict = torch::pickle_load(bytes).toGenericDict();
  std::vector<std::vector<torch::Tensor>> columns;
  // In the model's input order (kModelInputNames), which the fills below follow.
  for (const char* name : ogr3mot::kModelInputNames) columns.push_back(tensors(dict, name));
  std::vector<TrackingGraph> graphs(columns[0].size());
  for (std::size_t g = 0; g < graphs.size(); ++g) {
    fill(graphs[g].detection_features, columns[0][g]);
    fill(graphs[g].track_features, columns[1][g]);
    fill(graphs[g].detection_edge_features, columns[2][g]);
    fill(graphs[g].track_edge_features, columns[3][g]);
    fill(graphs[g].detection_edge_source, columns[4][g]);
    fill(graphs[g].detection_edge_target, columns[5][g]);
    fill(graphs[g].track_edge_track_node, columns[6][g]);
    fill(graphs[g].track_edge_detection, columns[7][g]);
  }

  ogr3mot::StderrLogSink log(ogr3mot::LogLevel::kInfo);
  const std::size_t window = std::stoul(argv[3]);
  const bool velocity = std::string(argv[4]) == "1";
  bool ok = true;
  ogr3mot::NmpClassifierOptions eager;
  eager.cuda_graphs = false;  // on by default
  for (const auto device : {ogr3mot::ComputeDevice::kCpu, ogr3mot::ComputeDevice::kCuda}) {
    ogr3mot::NmpClassifier classifier(argv[1], device, window, velocity, log, eager);
    ok =
        check(classifier, dict, graphs, "C++ NmpClassifier on " + classifier.computeDevice()) && ok;
    if (device == ogr3mot::ComputeDevice::kCuda) ok = ok && classifier.onCuda();
  }
  c10::cuda::CUDACachingAllocator::emptyCache();  // the eager classifiers' cached blocks
  const double before_load = usedGpuMiB();
  ogr3mot::NmpClassifierOptions with_graphs;
  with_graphs.cuda_graphs = true;
  ogr3mot::NmpClassifier replayed(argv[1], ogr3mot::ComputeDevice::kCuda, window, velocity, log,
                                  with_graphs);
  bool replayed_ok = false;
  double after_warm_up = 0.0;
  double after_run = 0.0;
  std::thread([&] {
    replayed_ok = check(replayed, dict, graphs, "C++ NmpClassifier with CUDA graphs");
    after_warm_up = usedGpuMiB();
    GraphScores scores;
    for (std::size_t frame = 0; frame < 10000; ++frame)
      replayed.classify(graphs[frame % graphs.size()], scores);
    after_run = usedGpuMiB();
  }).join();
  const ogr3mot::CudaGraphStats stats = replayed.cudaGraphStats();
  std::cout << "CUDA graphs: " << stats.captured << " buckets captured in " << stats.capture_ms
            << " ms, " << stats.replays << " replays, " << stats.eager_runs << " eager runs\n"
            << "GPU memory used: " << before_load << " MiB before loading, " << after_warm_up
            << " MiB after every bucket's capture (+" << after_warm_up - before_load << "), "
            << after_run << " MiB after 10,000 more frames (growth " << after_run - after_warm_up
            << " MiB)\n";
  ok =
      ok && replayed_ok && stats.replays > 0 && stats.eager_runs == 0 && after_run <= after_warm_up;
  return ok ? 0 : 1;
}
