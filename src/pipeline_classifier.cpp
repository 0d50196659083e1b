#include "ogr3mot/pipeline_classifier.h"

#include "ogr3mot/classifier_factory.h"
#ifdef OGR3MOT_WITH_TORCH
#include "ogr3mot/nmp_classifier.h"
#endif

namespace ogr3mot {

std::unique_ptr<Classifier> makePipelineClassifier(const PipelineConfig& config, LogSink& log) {
  if (config.classifier != "nmp") return makeClassifier(config);
  if (config.model_path.empty()) throw ConfigError("classifier 'nmp' needs a model_path");
#ifdef OGR3MOT_WITH_TORCH
  return std::make_unique<NmpClassifier>(
      config.model_path, computeDeviceFromName(config.device), config.tracker.window_frames,
      config.tracker.graph.use_velocity, log,
      NmpClassifierOptions{config.cpu_threads, config.cuda_graphs, config.cuda_precision});
#else
  (void)log;
  throw ConfigError(
      "classifier 'nmp' needs libtorch, and this build has none (OGR3MOT_WITH_TORCH)");
#endif
}

}  // namespace ogr3mot
