// The ROS map_server map description (the YAML half of a map).
//
//   image: floor.pgm            required; relative paths are relative to the YAML file
//   resolution: 0.05            required; metres per cell, > 0
//   origin: [x, y, yaw]         required; pose of the corner of cell (0,0) (the image's
//                               bottom-left pixel) in the map frame, metres / radians
//   negate: 0                   optional (default 0); 0/1 or true/false
//   occupied_thresh: 0.65       optional (default 0.65); in [0, 1]
//   free_thresh: 0.196          optional (default 0.196); in [0, 1], < occupied_thresh
//   mode: trinary               optional (default trinary); trinary | scale | raw
//
// Unknown keys are kept as warnings (MapYaml::warnings; other tools add their
// own keys), except a near-typo of a known key (edit distance <= 2, e.g.
// `occupied_tresh`), which is an error: its default would silently change
// the map. A key given twice, at any depth, is an error (infra::parseYaml).
// The map_server semantics of these values are implemented in map_loader.hpp.
//
// parseMapYaml is pure and total: any text (including binary garbage) gives a
// value or an Error whose message starts with "<source>:<line>:" and names the
// key and what was expected (control bytes escaped). It never throws and
// never crashes; it is a fuzz entry point.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"

namespace pecman::mapping {

/// How pixel values become cell values (see map_loader.hpp for the formulas).
enum class MapMode { kTrinary, kScale, kRaw };

/// Largest accepted YAML text (a map YAML is ~150 bytes; this guards the parser).
inline constexpr std::size_t kMaxMapYamlBytes = 64 * 1024;
/// Largest accepted |origin x|, |origin y| in metres.
inline constexpr double kMaxOriginMagnitude = 1.0e6;
/// Largest accepted resolution in metres per cell.
inline constexpr double kMaxResolution = 1000.0;

struct MapYaml {
  std::string image;              ///< image path exactly as written in the YAML
  int image_line = 0;             ///< line of the `image` key (for error messages)
  double resolution = 0.05;       ///< [m/cell], finite, in (0, kMaxResolution]
  core::Pose2 origin;             ///< pose of cell (0,0)'s outer corner [m, rad]
  bool negate = false;            ///< true: white is occupied, black is free
  double occupied_thresh = 0.65;  ///< occ > this: occupied (100)
  double free_thresh = 0.196;     ///< occ < this: free (0)
  MapMode mode = MapMode::kTrinary;
  /// "<source>:<line>: unknown key 'x' ignored", one per unknown key: the
  /// caller shows them (pecman-map2walls, pecman-world, pecman-sim).
  std::vector<std::string> warnings;
};

/// Parses map YAML text; `source` names the input in error messages.
core::Result<MapYaml> parseMapYaml(std::string_view text, std::string_view source);

/// "trinary", "scale" or "raw".
const char* modeName(MapMode mode);

}  // namespace pecman::mapping
