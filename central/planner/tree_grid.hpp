// The size of a Tree's node grid without building one (for memory bounds in
// config validation; implemented in tree.cpp, where the grid is built).
#pragma once

#include <cstddef>

#include "shared/core/geometry.hpp"

namespace pecman::planner {

/// The node-grid cells Tree(bounds, cell) allocates (at most ~4M).
std::size_t treeGridCells(const core::Box& bounds, double cell);

}  // namespace pecman::planner
