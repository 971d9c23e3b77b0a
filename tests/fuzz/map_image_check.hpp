// The map_image properties, shared by map_image (images of at most 2^10
// pixels: the decoders, the grid conversion and the wall extraction at full
// speed) and map_image_deep (2^14 pixels, the limits map_image had before).
//
// Input: byte 0 = mode (bits 0-1: trinary/scale/raw/trinary, bit 2: negate,
// bit 3: unknown_is_wall, bit 4: thin, bits 5-6: closing cells), then the
// image file bytes (PGM/PPM/PNG).
// Properties: never crashes or throws; an error names the source; an
// accepted image gives a grid of width * height cells, each -1 or 0..100;
// extracted walls are finite and lie within the reported bounds (1 mm slack);
// toWallMap accepts or refuses them without crashing.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/map_loader.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace pecman::fuzz {

inline void checkExtractedWalls(const core::OccupancyGrid& grid, std::uint8_t flags) {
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

/// Runs the properties on one input, images limited to `max_pixels` (and 256
/// pixels a side).
inline void checkMapImage(const std::uint8_t* data, std::size_t size, std::uint64_t max_pixels) {
  if (size == 0) return;
  const std::uint8_t flags = data[0];
  mapping::MapYaml yaml;
  yaml.image = "fuzz.pgm";
  yaml.mode = (flags & 3) == 1   ? mapping::MapMode::kScale
              : (flags & 3) == 2 ? mapping::MapMode::kRaw
                                 : mapping::MapMode::kTrinary;
  yaml.negate = (flags & 4) != 0;
  mapping::ImageLimits limits;
  limits.max_side = 256;
  limits.max_pixels = max_pixels;
  const auto grid =
      mapping::gridFromImageBytes(std::span(data + 1, size - 1), yaml, "fuzz.pgm", limits);
  if (!grid) {
    fuzzCheck(grid.error().message.find("fuzz.pgm") != std::string::npos,
              "image error does not name the source");
    return;
  }
  fuzzCheck(grid->data.size() == std::size_t{grid->width} * grid->height,
            "grid size != width * height");
  fuzzCheck(grid->width > 0 && grid->height > 0, "accepted an empty image");
  for (const std::int8_t v : grid->data)
    fuzzCheck(v >= -1 && v <= 100, "grid value outside -1..100");
  checkExtractedWalls(*grid, flags);
}

}  // namespace pecman::fuzz
