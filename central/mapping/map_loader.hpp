// ROS map_server maps (YAML + image) -> core::OccupancyGrid.
//
// Semantics (what map_server does; ROS 1 and ROS 2 agree except where noted):
//   - mean   = mean of the colour channels (a grey pixel's mean is its value).
//              In trinary mode an alpha channel is averaged in as a fourth
//              channel (both map_servers do this "to preserve behaviour").
//   - occ    = (maxval - mean) / maxval, or mean / maxval when negate is set
//              (maxval 255 for 8-bit images: occ = (255 - mean) / 255).
//   - trinary: occ > occupied_thresh -> 100; occ < free_thresh -> 0; else -1.
//   - scale:   a pixel that is not fully opaque -> -1; else as trinary, but
//              in-between values become rint(100 (occ - free) / (occ_th - free)).
//              (ROS 2 rule; ROS 1 wrote 1 + 98 ratio and only treated alpha 0
//              as unknown.)
//   - raw:     v = round(255 mean / maxval); 0 <= v <= 100 -> v, else -1;
//              negate and alpha are ignored. (ROS 2 rule; ROS 1 stored the
//              byte as is, so values above 127 wrapped.)
//   - rows: image row 0 is the TOP; grid row 0 is the BOTTOM (cell (0,0) is
//     the bottom-left pixel). origin [x, y, yaw] is the pose of cell (0,0)'s
//     outer corner; yaw rotates the whole grid about that corner.
// Everything here is deterministic and never throws.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "central/mapping/map_image.hpp"
#include "central/mapping/map_yaml.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::mapping {

/// Largest accepted image file [bytes].
inline constexpr std::uint64_t kMaxImageFileBytes = std::uint64_t{1} << 30;

/// Converts a decoded image into a grid with the YAML's semantics. Errors: an
/// image whose sample count does not match width * height * channels, or a
/// zero maxval. `source` names the image in messages.
core::Result<core::OccupancyGrid> imageToGrid(const MapImage& image, const MapYaml& yaml,
                                              std::string_view source);

/// decodeMapImage + imageToGrid: the image-bytes entry point (fuzzable).
core::Result<core::OccupancyGrid> gridFromImageBytes(std::span<const std::uint8_t> bytes,
                                                     const MapYaml& yaml, std::string_view source,
                                                     const ImageLimits& limits = {});

struct LoadedMap {
  MapYaml yaml;
  std::string yaml_path;
  std::string image_path;  ///< the image path as resolved (relative to the YAML's folder)
  core::OccupancyGrid grid;
};

/// Reads a map_server YAML file and its image. Relative image paths are
/// resolved against the YAML file's folder.
core::Result<LoadedMap> loadMap(const std::string& yaml_path, const ImageLimits& limits = {});

/// Reads a whole regular file (at most max_bytes; infra::readRegularFile:
/// FIFOs and devices are refused). Errors name the path and the cause.
core::Result<std::vector<std::uint8_t>> readFileBytes(const std::string& path,
                                                      std::uint64_t max_bytes);

}  // namespace pecman::mapping
