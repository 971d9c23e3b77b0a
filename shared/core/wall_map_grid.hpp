// The size of a WallMap's grid index without building one (for memory
// bounds in config validation). Kept out of wall_map.hpp on purpose: only
// the few places that bound memory include it.
#pragma once

#include <cstddef>

#include "shared/core/geometry.hpp"

namespace pecman::core {

/// The grid cells WallMap(bounds, cell_size) allocates (at most
/// WallMap::kMaxCells); an empty cell costs sizeof(std::vector<std::uint32_t>).
std::size_t wallMapGridCells(const Box& bounds, double cell_size);

}  // namespace pecman::core
