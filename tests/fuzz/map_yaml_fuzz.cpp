// Fuzz target map_yaml: mapping::parseMapYaml on any text (the YAML half of a
// ROS map_server map: pecman-map2walls, pecman-world world.map, the central
// server's static map).
// Properties: never crashes or throws; errors name the source; an accepted
// description has a finite resolution in (0, kMaxResolution], a finite origin
// within kMaxOriginMagnitude, thresholds in [0, 1] with free < occupied, and
// a non-empty image path.
#include <cmath>
#include <string_view>

#include "central/mapping/map_yaml.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pecman::mapping;
  using pecman::fuzz::fuzzCheck;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto y = parseMapYaml(text, "fuzz.yaml");
  if (!y) {
    fuzzCheck(y.error().message.rfind("fuzz.yaml", 0) == 0, "map YAML error does not name the source");
    return 0;
  }
  fuzzCheck(!y->image.empty(), "accepted a map YAML without an image");
  fuzzCheck(std::isfinite(y->resolution) && y->resolution > 0.0 && y->resolution <= kMaxResolution,
            "accepted resolution out of range");
  fuzzCheck(std::isfinite(y->origin.x) && std::isfinite(y->origin.y) && std::isfinite(y->origin.yaw),
            "accepted a non-finite origin");
  fuzzCheck(std::abs(y->origin.x) <= kMaxOriginMagnitude && std::abs(y->origin.y) <= kMaxOriginMagnitude,
            "accepted an origin beyond kMaxOriginMagnitude");
  fuzzCheck(y->free_thresh >= 0.0 && y->occupied_thresh <= 1.0 && y->free_thresh < y->occupied_thresh,
            "accepted thresholds out of order or range");
  return 0;
}
