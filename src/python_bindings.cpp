// ogr3mot_py: the C++ core for Python training and evaluation. Training graphs come from the
// same GraphBuilder and Tracker that deployment runs, so the features cannot drift apart.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "ogr3mot/graph_padding.h"
#include "ogr3mot/nmp_classifier.h"
#include "ogr3mot/pipeline_classifier.h"
#include "ogr3mot/pipeline_config.h"
#include "ogr3mot/training_graphs.h"

namespace py = pybind11;
using namespace ogr3mot;

namespace {

template <typename T>
py::array_t<T> array(const std::vector<T>& values, std::size_t columns = 0) {
  if (columns == 0) return py::array_t<T>(values.size(), values.data());
  return py::array_t<T>({values.size() / columns, columns}, values.data());
}

template <typename T>
std::vector<T> vector(const py::dict& graph, const char* key) {
  const auto values = graph[key].cast<py::array_t<T, py::array::c_style | py::array::forcecast>>();
  return {values.data(), values.data() + values.size()};
}

py::dict graphDict(const TrackingGraph& g) {
  py::dict d;
  d["num_frames"] = g.num_frames;
  d["detection_features"] = array(g.detection_features, kDetectionFeatureDim);
  d["detection_frame"] = array(g.detection_frame);
  d["detection_score"] = array(g.detection_score);
  d["detection_gt"] = array(g.detection_gt);
  d["track_features"] = array(g.track_features, kTrackFeatureDim);
  d["track_node_track"] = array(g.track_node_track);
  d["track_node_frame"] = array(g.track_node_frame);
  d["track_gt"] = array(g.track_gt);
  d["track_ids"] = array(g.track_ids);
  d["detection_edge_source"] = array(g.detection_edge_source);
  d["detection_edge_target"] = array(g.detection_edge_target);
  d["detection_edge_features"] = array(g.detection_edge_features, kDetectionEdgeFeatureDim);
  d["track_edge_track_node"] = array(g.track_edge_track_node);
  d["track_edge_detection"] = array(g.track_edge_detection);
  d["track_edge_features"] = array(g.track_edge_features, kTrackEdgeFeatureDim);
  return d;
}

TrackingGraph graphFromDict(const py::dict& d) {
  TrackingGraph g;
  g.detection_features = vector<float>(d, "detection_features");
  g.track_features = vector<float>(d, "track_features");
  g.detection_edge_features = vector<float>(d, "detection_edge_features");
  g.track_edge_features = vector<float>(d, "track_edge_features");
  g.detection_edge_source = vector<std::int64_t>(d, "detection_edge_source");
  g.detection_edge_target = vector<std::int64_t>(d, "detection_edge_target");
  g.track_edge_track_node = vector<std::int64_t>(d, "track_edge_track_node");
  g.track_edge_detection = vector<std::int64_t>(d, "track_edge_detection");
  return g;
}

py::list generateGraphs(const std::string& sequence_path, const std::string& config_path,
                        const AugmentationConfig& augmentation, const std::string& model_path,
                        const std::string& device, const std::string& driver_name) {
  PipelineConfig config = loadPipelineConfig(config_path);
  const Sequence sequence = readSequence(sequence_path);
  if (!sequence.detector_has_velocity) config.tracker.graph.use_velocity = false;
  config.classifier = model_path.empty() ? driver_name : "nmp";
  config.model_path = model_path;
  config.device = device;
  StderrLogSink log(LogLevel::kWarn);
  // The oracle drives through the generator's own labels (nullptr): stage one.
  std::unique_ptr<Classifier> driver;
  if (config.classifier != "oracle") driver = makePipelineClassifier(config, log);
  std::vector<LabelledGraph> graphs;
  {
    py::gil_scoped_release release;
    graphs = TrainingGraphGenerator(config, augmentation).generate(sequence, driver.get());
  }
  py::list out;
  for (const LabelledGraph& sample : graphs) {
    py::dict d = graphDict(sample.graph);
    d["label_detection"] = array(sample.labels.detection);
    d["label_detection_edge"] = array(sample.labels.detection_edge);
    d["label_track_edge"] = array(sample.labels.track_edge);
    out.append(d);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(ogr3mot_py, m) {
  m.doc() = "ogr3mot's C++ core for Python: training graphs and the NMP classifier";
  m.attr("FEATURE_SCHEMA_VERSION") = kFeatureSchemaVersion;
  m.attr("DETECTION_FEATURE_DIM") = kDetectionFeatureDim;
  m.attr("TRACK_FEATURE_DIM") = kTrackFeatureDim;
  m.attr("DETECTION_EDGE_FEATURE_DIM") = kDetectionEdgeFeatureDim;
  m.attr("TRACK_EDGE_FEATURE_DIM") = kTrackEdgeFeatureDim;
  m.attr("DETECTION_CLASS_COLUMN") = kDetectionClassColumn;
  m.attr("TRACK_CLASS_COLUMN") = kTrackClassColumn;
  py::list classes;
  for (const ObjectClass object_class : kAllObjectClasses)
    classes.append(std::string(className(object_class)));
  m.attr("CLASSES") = classes;
  py::list inputs;
  for (const char* name : kModelInputNames) inputs.append(name);
  m.attr("MODEL_INPUTS") = inputs;

  py::class_<AugmentationConfig>(m, "Augmentation")
      .def(py::init([](double drop_detection, double position_noise, double end_object,
                       double drop_track, std::uint32_t seed, double drop_all_tracks) {
             return AugmentationConfig{drop_detection, position_noise,  end_object,
                                       drop_track,     drop_all_tracks, seed};
           }),
           py::arg("drop_detection") = 0.0, py::arg("position_noise") = 0.0,
           py::arg("end_object") = 0.0, py::arg("drop_track") = 0.0, py::arg("seed") = 0,
           py::arg("drop_all_tracks") = 0.0)
      .def_readwrite("drop_detection", &AugmentationConfig::drop_detection)
      .def_readwrite("position_noise", &AugmentationConfig::position_noise)
      .def_readwrite("end_object", &AugmentationConfig::end_object)
      .def_readwrite("drop_track", &AugmentationConfig::drop_track)
      .def_readwrite("drop_all_tracks", &AugmentationConfig::drop_all_tracks)
      .def_readwrite("seed", &AugmentationConfig::seed);

  m.def("generate_graphs", &generateGraphs, py::arg("sequence"), py::arg("config"),
        py::arg("augmentation") = AugmentationConfig{}, py::arg("model") = "",
        py::arg("device") = "cpu", py::arg("driver") = "oracle",
        "Every graph the tracker builds over a sequence file, with ground-truth labels. Without a "
        "model the driver classifier ('oracle': stage one, or 'heuristic') drives the tracker; "
        "with one, the model does (stage two: the tracks the model makes itself).");

  m.def(
      "pad_graph",
      [](const py::dict& graph) {
        const TrackingGraph g = graphFromDict(graph);
        TrackingGraph padded;
        padGraph(g, bucketsFor(g), padded);
        return graphDict(padded);
      },
      py::arg("graph"),
      "The graph's model inputs padded to its CUDA-graph size buckets, as the C++ classifier's "
      "CUDA-graph path pads them (graph_padding.h).");

  py::class_<NmpClassifier>(m, "NmpClassifier")
      .def(py::init([](const std::string& path, const std::string& device,
                       std::size_t window_frames, bool use_velocity, bool cuda_graphs, bool tf32) {
             static StderrLogSink log(LogLevel::kWarn);
             NmpClassifierOptions options;
             options.cuda_graphs = cuda_graphs;
             options.cuda_precision = tf32 ? CudaPrecision::kTf32 : CudaPrecision::kFp32;
             return std::make_unique<NmpClassifier>(path, computeDeviceFromName(device),
                                                    window_frames, use_velocity, log, options);
           }),
           py::arg("model"), py::arg("device") = "cpu", py::arg("window_frames") = 3,
           py::arg("use_velocity") = true, py::arg("cuda_graphs") = false, py::arg("tf32") = false)
      .def_property_readonly("compute_device", &NmpClassifier::computeDevice)
      .def_property_readonly("cuda_graph_stats",
                             [](const NmpClassifier& classifier) {
                               const CudaGraphStats stats = classifier.cudaGraphStats();
                               py::dict out;
                               out["captured"] = stats.captured;
                               out["replays"] = stats.replays;
                               out["eager_runs"] = stats.eager_runs;
                               out["capture_ms"] = stats.capture_ms;
                               return out;
                             })
      .def("classify", [](NmpClassifier& classifier, const py::dict& graph) {
        const TrackingGraph g = graphFromDict(graph);
        const GraphScores scores = classifier.classify(g);
        py::dict out;
        out["detection"] = array(scores.detection);
        out["detection_edge"] = array(scores.detection_edge);
        out["track_edge"] = array(scores.track_edge);
        return out;
      });

  py::register_exception<ModelLoadError>(m, "ModelLoadError");
  py::register_exception<SequenceFormatError>(m, "SequenceFormatError", PyExc_ValueError);
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
}
