// visualization_msgs/MarkerArray builders for RViz: walls, paths, planner
// trees, King points, text labels. Pure: the header (frame, stamp) is passed in.
//
// Every marker is ADD with pose identity (w = 1), lifetime 0 (forever) and all
// coordinates in header.frame_id at height style.z. Re-publishing the same
// (ns, id) replaces a marker in RViz; deleteAll() first clears stale ones.
// Publish with dds::qos::markers() (RViz default QoS(5): reliable, volatile).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shared/core/geometry.hpp"
#include "shared/msg/header.hpp"
#include "shared/msg/sample.hpp"

namespace pecman::msg {

struct Color {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;  ///< each 0..1
};

struct MarkerStyle {
  std::string ns;        ///< marker namespace shown in RViz ("walls", "robot1/path")
  std::int32_t id = 0;   ///< unique within ns
  Color color;
  double width = 0.05;   ///< line width, sphere diameter or text height [m], > 0
  double z = 0.0;        ///< height of all points [m]
};

class MarkerArrayBuilder {
 public:
  explicit MarkerArrayBuilder(Header header) : header_(std::move(header)) {}

  /// Starts the array with a DELETEALL marker (clears everything RViz shows
  /// from this topic before the following markers are applied).
  MarkerArrayBuilder& deleteAll();
  /// LINE_LIST: one line per segment (walls, tree edges).
  MarkerArrayBuilder& lines(const MarkerStyle& style, std::span<const core::Segment> segments);
  /// LINE_STRIP through the points (a path).
  MarkerArrayBuilder& lineStrip(const MarkerStyle& style, std::span<const core::Vec2> points);
  /// SPHERE_LIST, diameter style.width (King points, robots, obstacles).
  MarkerArrayBuilder& spheres(const MarkerStyle& style, std::span<const core::Vec2> points);
  /// TEXT_VIEW_FACING at `at`, text height style.width.
  MarkerArrayBuilder& text(const MarkerStyle& style, core::Vec2 at, std::string text);

  std::size_t size() const { return markers_.size(); }

  /// Validates (finite points, width > 0 and finite, colour components in
  /// 0..1, header as in headerToDds) and builds the sample. Errors name the
  /// marker ("MarkerArray: markers[1] (ns 'walls', id 0) point 3 is not finite").
  Result<Sample<idl::MarkerArray>> build() const;

 private:
  struct Plain {
    std::int32_t type = 0;
    std::int32_t action = 0;
    MarkerStyle style;
    std::vector<core::Vec2> points;
    std::string text;
  };
  Header header_;
  std::vector<Plain> markers_;
};

/// Fleet defaults (colours and widths), one marker each.
/// Walls: grey lines, ns "walls". Path: a robot-coloured strip, ns
/// "robot<i>/path". Tree: thin robot-coloured lines, ns "robot<i>/tree". King
/// points: gold spheres, ns "king".
Result<Sample<idl::MarkerArray>> wallMarkers(std::span<const core::Segment> walls, const Header& header);
Result<Sample<idl::MarkerArray>> pathMarkers(std::span<const core::Vec2> path, std::int32_t robot,
                                             const Header& header);
Result<Sample<idl::MarkerArray>> treeMarkers(std::span<const core::Segment> edges, std::int32_t robot,
                                             const Header& header);
Result<Sample<idl::MarkerArray>> kingMarkers(std::span<const core::Vec2> points, const Header& header);

/// A distinct colour per robot index (cycles after 8).
Color robotColor(std::int32_t robot);

}  // namespace pecman::msg
