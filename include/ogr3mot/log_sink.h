#pragma once

#include <mutex>
#include <string>

namespace ogr3mot {

enum class LogLevel { kDebug, kInfo, kWarn, kError };

// Where the core library sends its messages. The core never logs through ROS; the ROS layer
// implements this with rosconsole, the CLI and tests with StderrLogSink.
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void log(LogLevel level, const std::string& message) = 0;
};

// Writes "[ogr3mot WARN] message" lines to stderr; messages below min_level are dropped. Safe to
// share between threads (the CLI tracks scenes in parallel).
class StderrLogSink : public LogSink {
 public:
  explicit StderrLogSink(LogLevel min_level = LogLevel::kInfo) : min_level_(min_level) {}
  void log(LogLevel level, const std::string& message) override;

 private:
  LogLevel min_level_;
  std::mutex mutex_;
};

}  // namespace ogr3mot
