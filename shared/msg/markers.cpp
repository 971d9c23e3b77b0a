#include "shared/msg/markers.hpp"

#include <cmath>

namespace pecman::msg {

using detail::fieldError;
using detail::num;

namespace {

constexpr const char* kArray = "MarkerArray";

std::string markerName(std::size_t i, const MarkerStyle& s) {
  return "markers[" + std::to_string(i) + "] (ns '" + s.ns + "', id " + std::to_string(s.id) + ")";
}

Result<void> checkStyle(std::size_t i, const MarkerStyle& s) {
  if (!std::isfinite(s.width) || !(s.width > 0.0)) {
    return fieldError(kArray, markerName(i, s) + " width = " + num(s.width) + " (must be finite and > 0)");
  }
  if (!std::isfinite(s.z)) return fieldError(kArray, markerName(i, s) + " z is not finite");
  const float c[4] = {s.color.r, s.color.g, s.color.b, s.color.a};
  for (float v : c) {
    if (!(v >= 0.0f && v <= 1.0f)) {
      return fieldError(kArray, markerName(i, s) + " colour component " + num(double{v}) + " is outside 0..1");
    }
  }
  return {};
}

}  // namespace

MarkerArrayBuilder& MarkerArrayBuilder::deleteAll() {
  Plain p;
  p.action = visualization_msgs_msg_dds__Marker_Constants_DELETEALL;
  markers_.insert(markers_.begin(), std::move(p));
  return *this;
}

MarkerArrayBuilder& MarkerArrayBuilder::lines(const MarkerStyle& style, std::span<const core::Segment> segments) {
  Plain p{visualization_msgs_msg_dds__Marker_Constants_LINE_LIST, 0, style, {}, {}};
  p.points.reserve(2 * segments.size());
  for (const core::Segment& s : segments) {
    p.points.push_back(s.a);
    p.points.push_back(s.b);
  }
  markers_.push_back(std::move(p));
  return *this;
}

MarkerArrayBuilder& MarkerArrayBuilder::lineStrip(const MarkerStyle& style, std::span<const core::Vec2> points) {
  markers_.push_back(Plain{visualization_msgs_msg_dds__Marker_Constants_LINE_STRIP, 0, style,
                           std::vector<core::Vec2>(points.begin(), points.end()), {}});
  return *this;
}

MarkerArrayBuilder& MarkerArrayBuilder::spheres(const MarkerStyle& style, std::span<const core::Vec2> points) {
  markers_.push_back(Plain{visualization_msgs_msg_dds__Marker_Constants_SPHERE_LIST, 0, style,
                           std::vector<core::Vec2>(points.begin(), points.end()), {}});
  return *this;
}

MarkerArrayBuilder& MarkerArrayBuilder::text(const MarkerStyle& style, core::Vec2 at, std::string label) {
  markers_.push_back(Plain{visualization_msgs_msg_dds__Marker_Constants_TEXT_VIEW_FACING, 0, style, {at},
                           std::move(label)});
  return *this;
}

Result<Sample<idl::MarkerArray>> MarkerArrayBuilder::build() const {
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    const Plain& p = markers_[i];
    if (p.action == visualization_msgs_msg_dds__Marker_Constants_DELETEALL) continue;
    if (auto r = checkStyle(i, p.style); !r) return r.error();
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      if (!core::isFinite(p.points[k])) {
        return fieldError(kArray, markerName(i, p.style) + " point " + std::to_string(k) + " is not finite");
      }
    }
    if (p.points.size() > UINT32_MAX) return fieldError(kArray, markerName(i, p.style) + " has too many points");
  }
  Sample<idl::MarkerArray> s;
  idl::Marker* out = detail::ddsSequence(s->markers, static_cast<std::uint32_t>(markers_.size()));
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    const Plain& p = markers_[i];
    idl::Marker& m = out[i];
    if (auto r = headerToDds(header_, kArray, m.header); !r) return r.error();
    m.ns = detail::ddsString(p.style.ns);
    m.id = p.style.id;
    m.type = p.type;
    m.action = p.action;
    m.pose.orientation.w = 1.0;  // the IDL default is not on the wire
    const bool text = p.type == visualization_msgs_msg_dds__Marker_Constants_TEXT_VIEW_FACING;
    if (text && !p.points.empty()) {
      m.pose.position = idl::Point{p.points[0].x(), p.points[0].y(), p.style.z};
    }
    // Lines use scale.x only; spheres x, y, z; text z (height).
    m.scale = idl::Vector3{p.style.width, p.style.width, p.style.width};
    m.color = idl::ColorRGBA{p.style.color.r, p.style.color.g, p.style.color.b, p.style.color.a};
    m.text = detail::ddsString(p.text);
    // texture_resource, texture, mesh_resource, mesh_file stay NULL/empty:
    // Cyclone writes a NULL string as "".
    if (text) continue;
    const auto n = static_cast<std::uint32_t>(p.points.size());
    idl::Point* pts = detail::ddsSequence(m.points, n);
    for (std::uint32_t k = 0; k < n; ++k) pts[k] = idl::Point{p.points[k].x(), p.points[k].y(), p.style.z};
  }
  return s;
}

Color robotColor(std::int32_t robot) {
  static constexpr Color kPalette[8] = {
      {0.12f, 0.47f, 0.71f, 1.0f}, {1.00f, 0.50f, 0.05f, 1.0f}, {0.17f, 0.63f, 0.17f, 1.0f},
      {0.84f, 0.15f, 0.16f, 1.0f}, {0.58f, 0.40f, 0.74f, 1.0f}, {0.55f, 0.34f, 0.29f, 1.0f},
      {0.89f, 0.47f, 0.76f, 1.0f}, {0.09f, 0.75f, 0.81f, 1.0f}};
  const std::int32_t i = robot < 0 ? 0 : robot % 8;
  return kPalette[i];
}

Result<Sample<idl::MarkerArray>> wallMarkers(std::span<const core::Segment> walls, const Header& header) {
  return MarkerArrayBuilder(header).lines({"walls", 0, {0.3f, 0.3f, 0.3f, 1.0f}, 0.05, 0.0}, walls).build();
}

Result<Sample<idl::MarkerArray>> pathMarkers(std::span<const core::Vec2> path, std::int32_t robot,
                                             const Header& header) {
  const std::string ns = "robot" + std::to_string(robot) + "/path";
  return MarkerArrayBuilder(header).lineStrip({ns, 0, robotColor(robot), 0.08, 0.05}, path).build();
}

Result<Sample<idl::MarkerArray>> treeMarkers(std::span<const core::Segment> edges, std::int32_t robot,
                                             const Header& header) {
  Color c = robotColor(robot);
  c.a = 0.35f;
  const std::string ns = "robot" + std::to_string(robot) + "/tree";
  return MarkerArrayBuilder(header).lines({ns, 0, c, 0.01, 0.02}, edges).build();
}

Result<Sample<idl::MarkerArray>> kingMarkers(std::span<const core::Vec2> points, const Header& header) {
  return MarkerArrayBuilder(header).spheres({"king", 0, {1.0f, 0.84f, 0.0f, 1.0f}, 0.4, 0.1}, points).build();
}

}  // namespace pecman::msg
