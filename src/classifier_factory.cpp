#include "ogr3mot/classifier_factory.h"

#include "ogr3mot/heuristic_classifier.h"
#include "ogr3mot/oracle_classifier.h"

namespace ogr3mot {

std::unique_ptr<Classifier> makeClassifier(const PipelineConfig& config) {
  if (config.classifier == "heuristic") {
    return std::make_unique<HeuristicClassifier>(config.tracker.graph, config.heuristic);
  }
  if (config.classifier == "oracle") return std::make_unique<OracleClassifier>();
  throw ConfigError("classifier '" + config.classifier +
                    "' is not one of heuristic, oracle (nmp: see makePipelineClassifier)");
}

}  // namespace ogr3mot
