#pragma once

#include <ros/ros.h>

#include <boost/make_shared.hpp>

#include "messages.h"  // first: see messages.h

namespace ogr3mot::ros {

// The nodelet side of every track output adapter: ogr3mot/Track3DArray in, another stack's
// message out, built once and published as a shared pointer (no copy inside a manager). A
// Converter names its output message (`Output`) and topic (`kTopic`) and fills one message from
// one track array: `static void convert(const ogr3mot::Track3DArray&, Output&)`.
//   sub: tracks (ogr3mot/Track3DArray)   pub: Converter::kTopic (Converter::Output)
template <typename Converter>
class TrackOutput {
 public:
  using Output = typename Converter::Output;

  TrackOutput(::ros::NodeHandle nh, ::ros::NodeHandle /*pnh*/) : nh_(nh) {
    publisher_ = nh_.advertise<Output>(Converter::kTopic, 10);
    subscriber_ = nh_.subscribe("tracks", 10, &TrackOutput::onTracks, this);
  }

 private:
  void onTracks(const ogr3mot::Track3DArray::ConstPtr& tracks) {
    auto out = boost::make_shared<Output>();
    Converter::convert(*tracks, *out);
    publisher_.publish(boost::shared_ptr<const Output>(std::move(out)));
  }

  ::ros::NodeHandle nh_;
  ::ros::Publisher publisher_;
  ::ros::Subscriber subscriber_;
};

}  // namespace ogr3mot::ros
