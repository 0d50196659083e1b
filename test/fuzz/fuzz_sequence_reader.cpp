// libFuzzer harness: any bytes as a sequence file. The reader may refuse them only with a
// SequenceFormatError; anything else (a crash, another exception, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "ogr3mot/sequence_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ogr3mot::fuzz::writeInput(data, size, ".json");
  try {
    const ogr3mot::Sequence sequence = ogr3mot::readSequence(path);
    for (const ogr3mot::SequenceFrame& frame : sequence.frames) {
      for (const ogr3mot::Detection& detection : frame.frame.detections) {
        // A detection's ground-truth index, where given, names an instance of the file.
        if (detection.gt_instance_id &&
            (*detection.gt_instance_id < 0 ||
             static_cast<std::size_t>(*detection.gt_instance_id) >= sequence.instances.size())) {
          __builtin_trap();
        }
      }
    }
  } catch (const ogr3mot::SequenceFormatError&) {
  }
  return 0;
}
