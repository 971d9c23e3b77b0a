// Layout: a small toolkit for building procedural floor plans out of wall
// segments (walls with doorways, rooms, furniture that cannot block).
#pragma once

#include <vector>

#include "shared/core/rng.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::sim {

class Layout {
 public:
  Layout(double width, double height) : w_(width), h_(height) {}

  double width() const { return w_; }
  double height() const { return h_; }
  std::size_t count() const { return walls_.size(); }
  const std::vector<core::Segment>& walls() const { return walls_; }
  const std::vector<core::Vec2>& doors() const { return doors_; }

  void wall(double x1, double y1, double x2, double y2);
  /// An axis-aligned wall from a to b with doorways of width `door` centred
  /// at the given distances along it (doors closer than a door width to an
  /// end or to each other are dropped).
  void wallWithDoors(core::Vec2 a, core::Vec2 b, std::vector<double> centres, double door);
  /// The four outer walls.
  void outline();
  /// Adds one furniture/partition segment inside `room` if it keeps
  /// `passage` metres from every wall it does not touch and from every door,
  /// so it can never close a passage. Tries up to `attempts` random
  /// placements; returns whether one was added.
  bool furniture(const core::Box& room, core::Rng& rng, double passage, double min_len,
                 double max_len, int attempts = 40);
  /// Adds furniture in random rooms until `target` walls exist (or gives up).
  void fillTo(std::size_t target, const std::vector<core::Box>& rooms, core::Rng& rng,
              double passage);

  core::WallMap toWallMap() const;

 private:
  bool placeable(const core::Segment& s, double passage) const;
  double w_, h_;
  std::vector<core::Segment> walls_;
  std::vector<core::Vec2> doors_;
};

}  // namespace pecman::sim
