// Fuzz target map_image: map image bytes (PGM/PPM/PNG) -> occupancy grid ->
// wall segments, i.e. the pixel half of pecman-map2walls and of every map the
// central server or pecman-world loads, and the grid -> walls extraction the
// central server runs on every robot's /map.
//
// Input: byte 0 = mode (bits 0-1: trinary/scale/raw/trinary, bit 2: negate,
// bit 3: unknown_is_wall, bit 4: thin, bits 5-6: closing cells), then the
// image file bytes. Limits are small (max 256 px a side, 2^14 pixels) so a
// run spends its time on parsing, not on big images.
// Properties: never crashes or throws; an accepted image gives a grid of
// width * height cells, each -1 or 0..100; extracted walls are finite and
// lie within the reported bounds (1 mm slack).
#include <cmath>
#include <span>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/map_loader.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace {

using namespace pecman;
using fuzz::fuzzCheck;

void checkWalls(const core::OccupancyGrid& grid, std::uint8_t flags) {
  mapping::ExtractParams p;
  p.unknown_is_wall = (flags & 0x08) != 0;
  p.thin = (flags & 0x10) != 0 && !p.unknown_is_wall;
  p.closing_cells = (flags >> 5) & 3;
  const auto walls = mapping::extractWalls(grid, p);
  if (!walls) return;
  const core::Box& b = walls->bounds;
  for (const core::Segment& s : walls->segments) {
    fuzzCheck(core::isFinite(s.a) && core::isFinite(s.b), "extracted wall is not finite");
    fuzzCheck(b.contains(s.a, 1e-3) && b.contains(s.b, 1e-3), "extracted wall outside the bounds");
  }
  (void)mapping::toWallMap(*walls);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t flags = data[0];
  mapping::MapYaml yaml;
  yaml.image = "fuzz.pgm";
  yaml.mode = (flags & 3) == 1 ? mapping::MapMode::kScale
              : (flags & 3) == 2 ? mapping::MapMode::kRaw
                                 : mapping::MapMode::kTrinary;
  yaml.negate = (flags & 4) != 0;
  mapping::ImageLimits limits;
  limits.max_side = 256;
  limits.max_pixels = std::uint64_t{1} << 14;
  const auto grid = mapping::gridFromImageBytes(std::span(data + 1, size - 1), yaml, "fuzz.pgm", limits);
  if (!grid) {
    fuzzCheck(grid.error().message.find("fuzz.pgm") != std::string::npos, "image error does not name the source");
    return 0;
  }
  fuzzCheck(grid->data.size() == std::size_t{grid->width} * grid->height, "grid size != width * height");
  fuzzCheck(grid->width > 0 && grid->height > 0, "accepted an empty image");
  for (const std::int8_t v : grid->data) fuzzCheck(v >= -1 && v <= 100, "grid value outside -1..100");
  checkWalls(*grid, flags);
  return 0;
}
