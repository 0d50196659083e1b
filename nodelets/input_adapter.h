#pragma once

#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <string>

#include "adapter_counts.h"  // includes messages.h first: see messages.h
#include "label_map.h"

namespace ogr3mot::ros {

// The nodelet side of every input adapter: another stack's detection array in,
// ogr3mot/Detection3DArray out under the input's header, published as a shared pointer (no
// copy inside a manager). A Converter names its input message (`Input`), its diagnostics name
// (`kName`), its shipped label map (`kShippedLabels`, relative to the package) and converts one
// array: `static void convert(const Input&, const LabelMap&, AdapterCounts&,
// ogr3mot::Detection3DArray&)`, counting whatever it drops or changes.
//   sub: detections_in (Converter::Input)   pub: detections_out (ogr3mot/Detection3DArray)
//   ~label_map (string, default the package's Converter::kShippedLabels)
template <typename Converter>
class InputAdapter {
 public:
  using Input = typename Converter::Input;

  InputAdapter(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
      : nh_(nh),
        labels_(LabelMap::fromParameter(pnh, Converter::kShippedLabels)),
        counts_(nh_, pnh, Converter::kName) {
    publisher_ = nh_.advertise<ogr3mot::Detection3DArray>("detections_out", 10);
    subscriber_ = nh_.subscribe("detections_in", 10, &InputAdapter::onInput, this);
    ROS_INFO_NAMED(pnh.getNamespace(), "%s: %zu %s labels mapped", pnh.getNamespace().c_str(),
                   labels_.size(), Converter::kName);
  }

 private:
  void onInput(const typename Input::ConstPtr& message) {
    auto converted = boost::make_shared<ogr3mot::Detection3DArray>();
    converted->header = message->header;
    Converter::convert(*message, labels_, counts_, *converted);
    counts_.countArray(converted->detections.size());
    publisher_.publish(boost::shared_ptr<const ogr3mot::Detection3DArray>(std::move(converted)));
  }

  ::ros::NodeHandle nh_;
  LabelMap labels_;
  AdapterCounts counts_;
  ::ros::Publisher publisher_;
  ::ros::Subscriber subscriber_;
};

}  // namespace ogr3mot::ros
