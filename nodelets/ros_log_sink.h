#pragma once

#include <ros/console.h>

#include <string>

#include "messages.h"  // first: see messages.h
#include "ogr3mot/log_sink.h"

namespace ogr3mot::ros {

// The core library's messages, through rosconsole under the given logger name.
class RosLogSink : public LogSink {
 public:
  explicit RosLogSink(std::string name) : name_(std::move(name)) {}
  void log(LogLevel level, const std::string& message) override {
    switch (level) {
      case LogLevel::kDebug:
        ROS_DEBUG_NAMED(name_, "%s", message.c_str());
        break;
      case LogLevel::kInfo:
        ROS_INFO_NAMED(name_, "%s", message.c_str());
        break;
      case LogLevel::kWarn:
        ROS_WARN_NAMED(name_, "%s", message.c_str());
        break;
      case LogLevel::kError:
        ROS_ERROR_NAMED(name_, "%s", message.c_str());
        break;
    }
  }

 private:
  std::string name_;
};

}  // namespace ogr3mot::ros
