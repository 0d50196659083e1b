// libFuzzer harness: any bytes as a pipeline YAML. The loader may refuse them only with a
// ConfigError; a config it accepts must hold values inside the documented ranges.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "ogr3mot/pipeline_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ogr3mot::fuzz::writeInput(data, size, ".yaml");
  try {
    const ogr3mot::PipelineConfig config = ogr3mot::loadPipelineConfig(path);
    const ogr3mot::TrackerConfig& tracker = config.tracker;
    const bool in_range =
        tracker.window_frames >= 1 && tracker.window_frames <= 12 &&
        tracker.updater.max_candidates_per_frame >= 1 &&
        tracker.updater.max_candidates_per_frame <= 8 && tracker.updater.node_threshold >= 0.0F &&
        tracker.updater.node_threshold <= 1.0F && tracker.updater.edge_threshold >= 0.0F &&
        tracker.updater.edge_threshold <= 1.0F;
    if (!in_range) __builtin_trap();
  } catch (const ogr3mot::ConfigError&) {
  }
  return 0;
}
