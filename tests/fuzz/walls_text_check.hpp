// The walls_text properties, shared by the walls_text target (a coarse grid
// index: the parser and formatter at full speed) and walls_text_deep (the
// loaders' 1 m grid: the index allocation and wall registration as
// pecman-sim --walls and pecman-world build them, up to WallMap::kMaxCells).
//
// Properties: never crashes; errors start with "<source>:<line>:"; an
// accepted map round-trips exactly through formatWalls (same bounds, same
// walls, in order) and formats again to the same text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "shared/core/walls_io.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace pecman::fuzz {

/// Runs the properties on `data` parsed with grid cell `cell_size` [m].
inline void checkWallsText(const std::uint8_t* data, std::size_t size, double cell_size) {
  using namespace pecman::core;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto map = parseWalls(text, "fuzz.walls", cell_size);
  if (!map) {
    fuzzCheck(map.error().message.rfind("fuzz.walls:", 0) == 0,
              "walls error does not name the source");
    return;
  }
  const std::string out = formatWalls(*map);
  const auto back = parseWalls(out, "formatted", cell_size);
  fuzzCheck(back.ok(), "formatWalls output does not parse");
  fuzzCheck(back->bounds().min == map->bounds().min && back->bounds().max == map->bounds().max,
            "bounds do not round-trip");
  fuzzCheck(back->size() == map->size(), "wall count does not round-trip");
  for (std::size_t i = 0; i < map->size(); ++i) {
    fuzzCheck(back->wall(i).a == map->wall(i).a && back->wall(i).b == map->wall(i).b,
              "a wall does not round-trip");
  }
  fuzzCheck(formatWalls(*back) == out, "formatWalls is not stable");
}

}  // namespace pecman::fuzz
