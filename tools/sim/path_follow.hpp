// Following a path polyline.
#pragma once

#include <vector>

#include "shared/core/geometry.hpp"

namespace pecman::sim {

/// The point reached by moving `distance` metres along the polyline from its
/// first point (the last point if the polyline is shorter; the first if it
/// has fewer than two points).
core::Vec2 advanceAlong(const std::vector<core::Vec2>& polyline, double distance);

/// Pure pursuit carrot: the point `lookahead` metres along the polyline from
/// the point of it closest to `pos` (searching from the start).
core::Vec2 lookaheadPoint(const std::vector<core::Vec2>& polyline, const core::Vec2& pos,
                          double lookahead);

}  // namespace pecman::sim
