#include "ogr3mot/log_sink.h"

#include <iostream>

namespace ogr3mot {

namespace {
const char* levelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "DEBUG";
    case LogLevel::kInfo:
      return "INFO";
    case LogLevel::kWarn:
      return "WARN";
    case LogLevel::kError:
      return "ERROR";
  }
  return "?";
}
}  // namespace

void StderrLogSink::log(LogLevel level, const std::string& message) {
  if (level < min_level_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  std::cerr << "[ogr3mot " << levelName(level) << "] " << message << '\n';
}

}  // namespace ogr3mot
