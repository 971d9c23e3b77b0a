// Fuzz target walls_text: core::parseWalls on any text (the walls format of
// pecman-sim --walls, pecman-world world.walls, pecman-map2walls output).
// Properties: never crashes; errors start with "<source>:<line>:"; an accepted
// map round-trips exactly through formatWalls (same bounds, same walls, in
// order) and formats again to the same text.
#include <string>
#include <string_view>

#include "shared/core/walls_io.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pecman::core;
  using pecman::fuzz::fuzzCheck;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto map = parseWalls(text, "fuzz.walls");
  if (!map) {
    fuzzCheck(map.error().message.rfind("fuzz.walls:", 0) == 0, "walls error does not name the source");
    return 0;
  }
  const std::string out = formatWalls(*map);
  const auto back = parseWalls(out, "formatted");
  fuzzCheck(back.ok(), "formatWalls output does not parse");
  fuzzCheck(back->bounds().min == map->bounds().min && back->bounds().max == map->bounds().max,
            "bounds do not round-trip");
  fuzzCheck(back->size() == map->size(), "wall count does not round-trip");
  for (std::size_t i = 0; i < map->size(); ++i) {
    fuzzCheck(back->wall(i).a == map->wall(i).a && back->wall(i).b == map->wall(i).b,
              "a wall does not round-trip");
  }
  fuzzCheck(formatWalls(*back) == out, "formatWalls is not stable");
  return 0;
}
