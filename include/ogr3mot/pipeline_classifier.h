#pragma once

#include <memory>

#include "ogr3mot/classifier.h"
#include "ogr3mot/log_sink.h"
#include "ogr3mot/pipeline_config.h"

namespace ogr3mot {

// Every classifier a pipeline config can name: "nmp" (the learned model at config.model_path on
// config.device), or what makeClassifier() builds ("heuristic", "oracle").
std::unique_ptr<Classifier> makePipelineClassifier(const PipelineConfig& config, LogSink& log);

}  // namespace ogr3mot
