#include "track_markers.h"

#include <boost/make_shared.hpp>
#include <cmath>
#include <cstdio>
#include <set>

namespace ogr3mot::ros {

namespace {

constexpr const char* kNamespaces[] = {"boxes", "labels", "velocity", "trails"};

// Distinct colours for consecutive ids: hue steps by the golden ratio.
std_msgs::ColorRGBA colourOf(std::uint32_t id) {
  const double hue = std::fmod(id * 0.618033988749895, 1.0) * 6.0;
  const double x = 1.0 - std::abs(std::fmod(hue, 2.0) - 1.0);
  const int sector = static_cast<int>(hue);
  const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  std_msgs::ColorRGBA colour;
  colour.r = static_cast<float>(rgb[sector][0]);
  colour.g = static_cast<float>(rgb[sector][1]);
  colour.b = static_cast<float>(rgb[sector][2]);
  colour.a = 0.8F;
  return colour;
}

visualization_msgs::Marker baseMarker(const std_msgs::Header& header, const char* ns,
                                      std::uint32_t id, int type) {
  visualization_msgs::Marker marker;
  marker.header = header;
  marker.ns = ns;
  marker.id = static_cast<int>(id);
  marker.type = type;
  marker.action = visualization_msgs::Marker::ADD;
  marker.pose.orientation.w = 1.0;
  marker.lifetime = ::ros::Duration(0);  // explicit DELETE instead of timeouts
  return marker;
}

}  // namespace

TrackMarkers::TrackMarkers(::ros::NodeHandle nh, ::ros::NodeHandle pnh) {
  int trail_length = static_cast<int>(trail_length_);
  pnh.param("trail_length", trail_length, trail_length);
  trail_length_ = static_cast<std::size_t>(std::max(2, trail_length));
  track_publisher_ = nh.advertise<visualization_msgs::MarkerArray>("track_markers", 10);
  detection_publisher_ = nh.advertise<visualization_msgs::MarkerArray>("detection_markers", 10);
  track_subscriber_ = nh.subscribe("tracks", 10, &TrackMarkers::onTracks, this);
  detection_subscriber_ = nh.subscribe("detections", 10, &TrackMarkers::onDetections, this);
}

visualization_msgs::MarkerArray::Ptr TrackMarkers::trackMarkers(
    const ogr3mot::Track3DArray& tracks) {
  auto markers = boost::make_shared<visualization_msgs::MarkerArray>();
  std::set<std::uint32_t> present;
  for (const ogr3mot::Track3D& track : tracks.tracks) {
    present.insert(track.id);
    std_msgs::ColorRGBA colour = colourOf(track.id);
    if (!track.confirmed) colour.a = 0.25F;  // published only with ~publish_unconfirmed

    visualization_msgs::Marker box =
        baseMarker(tracks.header, "boxes", track.id, visualization_msgs::Marker::CUBE);
    box.pose = track.pose;
    box.scale = track.size;
    box.color = colour;
    markers->markers.push_back(box);

    visualization_msgs::Marker label =
        baseMarker(tracks.header, "labels", track.id, visualization_msgs::Marker::TEXT_VIEW_FACING);
    label.pose.position = track.pose.position;
    label.pose.position.z += 0.5 * track.size.z + 0.6;
    label.scale.z = 0.8;
    label.color = colour;
    label.color.a = 1.0F;
    char text[96];
    std::snprintf(text, sizeof(text), "%u %s %.2f", track.id, track.label.c_str(),
                  track.tracking_score);
    label.text = text;
    markers->markers.push_back(label);

    visualization_msgs::Marker arrow =
        baseMarker(tracks.header, "velocity", track.id, visualization_msgs::Marker::ARROW);
    geometry_msgs::Point tip = track.pose.position;
    tip.x += track.velocity.x;  // one second ahead
    tip.y += track.velocity.y;
    tip.z += track.velocity.z;
    arrow.points = {track.pose.position, tip};
    arrow.scale.x = 0.2;
    arrow.scale.y = 0.4;
    arrow.scale.z = 0.4;
    arrow.color = colour;
    markers->markers.push_back(arrow);

    std::deque<geometry_msgs::Point>& trail = trails_[track.id];
    trail.push_back(track.pose.position);
    while (trail.size() > trail_length_) trail.pop_front();
    visualization_msgs::Marker line =
        baseMarker(tracks.header, "trails", track.id, visualization_msgs::Marker::LINE_STRIP);
    line.points.assign(trail.begin(), trail.end());
    if (line.points.size() == 1) line.points.push_back(line.points.front());
    line.scale.x = 0.15;
    line.color = colour;
    markers->markers.push_back(line);
  }
  for (auto it = trails_.begin(); it != trails_.end();) {
    if (present.count(it->first) > 0) {
      ++it;
      continue;
    }
    for (const char* ns : kNamespaces) {
      visualization_msgs::Marker gone =
          baseMarker(tracks.header, ns, it->first, visualization_msgs::Marker::CUBE);
      gone.action = visualization_msgs::Marker::DELETE;
      markers->markers.push_back(gone);
    }
    it = trails_.erase(it);
  }
  return markers;
}

visualization_msgs::MarkerArray::Ptr TrackMarkers::detectionMarkers(
    const ogr3mot::Detection3DArray& detections) {
  auto markers = boost::make_shared<visualization_msgs::MarkerArray>();
  visualization_msgs::Marker clear =
      baseMarker(detections.header, "detections", 0, visualization_msgs::Marker::CUBE);
  clear.action = visualization_msgs::Marker::DELETEALL;  // the count changes every frame
  markers->markers.push_back(clear);
  std::uint32_t id = 0;
  for (const ogr3mot::Detection3D& detection : detections.detections) {
    visualization_msgs::Marker box =
        baseMarker(detections.header, "detections", id++, visualization_msgs::Marker::CUBE);
    box.pose = detection.pose;
    box.scale = detection.size;
    box.color.r = box.color.g = box.color.b = 0.7F;
    box.color.a = 0.3F + 0.5F * std::min(1.0F, std::max(0.0F, detection.score));
    markers->markers.push_back(box);
  }
  return markers;
}

void TrackMarkers::onTracks(const ogr3mot::Track3DArray::ConstPtr& tracks) {
  track_publisher_.publish(visualization_msgs::MarkerArray::ConstPtr(trackMarkers(*tracks)));
}

void TrackMarkers::onDetections(const ogr3mot::Detection3DArray::ConstPtr& detections) {
  detection_publisher_.publish(
      visualization_msgs::MarkerArray::ConstPtr(detectionMarkers(*detections)));
}

}  // namespace ogr3mot::ros
