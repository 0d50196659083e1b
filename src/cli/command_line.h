#pragma once

#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

namespace ogr3mot::cli {

// Walks argv for the offline tools (ogr3mot_track, ogr3mot_bev): each argument in turn, its value
// for "--flag VALUE" options, --help, and usage errors. Tools only (it exits the process), so it
// lives beside their mains, not in the core library.
class CommandLine {
 public:
  CommandLine(std::string program, std::string usage, int argc, char** argv)
      : program_(std::move(program)), usage_(std::move(usage)), argc_(argc), argv_(argv) {}

  // Advances to the next argument; false after the last. --help / -h prints the usage and exits 0.
  bool next() {
    if (++index_ >= argc_) return false;
    arg_ = argv_[index_];
    if (arg_ == "--help" || arg_ == "-h") {
      std::cout << usage_;
      std::exit(0);
    }
    return true;
  }
  const std::string& arg() const { return arg_; }
  // The value of the current option: the next argument.
  std::string value() {
    if (index_ + 1 >= argc_) fail(arg_ + " needs a value");
    return argv_[++index_];
  }
  // The value of the current option as a number; a usage error if it is none.
  double number() {
    const std::string text = value();
    char* end = nullptr;
    const double parsed = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') fail(arg_ + " needs a number, not '" + text + "'");
    return parsed;
  }
  [[noreturn]] void fail(const std::string& message) const {
    std::cerr << program_ << ": " << message << "\n\n" << usage_;
    std::exit(2);
  }

 private:
  std::string program_;
  std::string usage_;
  int argc_;
  char** argv_;
  int index_ = 0;
  std::string arg_;
};

}  // namespace ogr3mot::cli
