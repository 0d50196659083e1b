#pragma once

#include "messages.h"  // first: see messages.h

#include <nodelet/nodelet.h>

#include <memory>

namespace ogr3mot::ros {

// The thin nodelet around an implementation class constructed from (nh, pnh): the
// implementation lives as long as the nodelet and is destroyed with it (never statically).
template <typename Impl>
class ImplNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    impl_ = std::make_unique<Impl>(getNodeHandle(), getPrivateNodeHandle());
  }
  std::unique_ptr<Impl> impl_;
};

}  // namespace ogr3mot::ros
