#pragma once

#include <memory>

#include "ogr3mot/classifier.h"
#include "ogr3mot/pipeline_config.h"

namespace ogr3mot {

// The classifier a pipeline config names: "heuristic" or "oracle". Throws ConfigError for any
// other name ("nmp" needs the learned model, which this build does not provide yet).
std::unique_ptr<Classifier> makeClassifier(const PipelineConfig& config);

}  // namespace ogr3mot
