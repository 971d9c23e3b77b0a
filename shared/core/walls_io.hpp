// The walls text format.
//
//   # comment (anywhere on a line: the rest of the line is ignored)
//   bounds W H            first non-blank line: the map is [0, W] x [0, H] metres
//   origin X Y            optional, right after bounds: the map is [X, X+W] x [Y, Y+H]
//   x1 y1 x2 y2           one wall segment per line, in metres
//
// Blank lines are fine. Bad input gives an Error whose message starts with
// "<source>:<line>:" and says what was expected; nothing here throws or crashes.
#pragma once

#include <string>
#include <string_view>

#include "shared/core/result.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::core {

/// Largest accepted width/height in metres (guards memory against typos).
inline constexpr double kMaxMapExtent = 100000.0;
/// Largest accepted |X|, |Y| of `origin` in metres (as mapping::kMaxOriginMagnitude
/// and msg::DecodeLimits): beyond it the bounds lose their width to rounding.
inline constexpr double kMaxMapOrigin = 1.0e6;

/// Parses walls text; `source` names the input in error messages (a file name).
Result<WallMap> parseWalls(std::string_view text, std::string_view source,
                           double cell_size = 1.0);
/// Reads (infra::readRegularFile: a regular file of at most 64 MiB; FIFOs
/// and devices are refused without reading) and parses a walls file. A
/// leading UTF-8 byte order mark is skipped (parseWalls too).
Result<WallMap> loadWallsFile(const std::string& path, double cell_size = 1.0);
/// Formats a map in the walls text format (round-trips exactly: 17 digits).
std::string formatWalls(const WallMap& map);
/// Writes formatWalls(map) to `path`.
Result<void> saveWallsFile(const WallMap& map, const std::string& path);

}  // namespace pecman::core
