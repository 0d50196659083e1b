#pragma once

#include <memory>

#include "ogr3mot/classifier.h"
#include "ogr3mot/pipeline_config.h"

namespace ogr3mot {

// The model-free classifiers a pipeline config can name: "heuristic" or "oracle". Throws
// ConfigError for any other name; makePipelineClassifier() (ogr3mot_pipeline) adds "nmp".
std::unique_ptr<Classifier> makeClassifier(const PipelineConfig& config);

}  // namespace ogr3mot
