#pragma once

#include <nodelet/nodelet.h>

#include <exception>
#include <memory>

#include "messages.h"  // first: see messages.h

namespace ogr3mot::ros {

// The thin nodelet around an implementation class constructed from (nh, pnh): the
// implementation lives as long as the nodelet and is destroyed with it (never statically).
template <typename Impl>
class ImplNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<Impl>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& error) {
      // The loader only says "Failed to load nodelet": the reason (a ConfigError, a
      // ModelLoadError, an unknown device) goes to the log here, then the load fails.
      NODELET_FATAL("cannot start: %s", error.what());
      throw;
    }
  }
  std::unique_ptr<Impl> impl_;
};

}  // namespace ogr3mot::ros
