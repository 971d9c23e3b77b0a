// Map images: decoding the pixel half of a ROS map_server map.
//
// Supported: Netpbm PGM (P2 ascii, P5 binary) and PPM (P3, P6), maxval 1..65535
// (16-bit samples big-endian), header comments anywhere between header tokens
// (and between P2/P3 samples); PNG of any bit depth and colour type (grey, grey
// + alpha, palette, RGB, RGBA; decoded by OpenCV, 16-bit kept as 16-bit).
//
// decodeMapImage is pure and total: any bytes give an image or an Error naming
// the source, the place (header token, P2 line, pixel) and what was expected.
// Dimensions are checked against ImageLimits BEFORE any pixel memory is
// allocated, so a tiny file claiming a huge image is refused cheaply. It is a
// fuzz entry point.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "shared/core/result.hpp"

namespace pecman::mapping {

struct ImageLimits {
  std::uint32_t max_side = 1u << 15;                   ///< largest width or height [pixels]
  std::uint64_t max_pixels = std::uint64_t{64} << 20;  ///< largest width * height
};

/// A decoded image, rows from the TOP (file order), channels interleaved.
/// channels: 1 grey, 2 grey + alpha, 3 colour, 4 colour + alpha (alpha last;
/// colour order is not specified: only the mean of the colours is used).
/// Samples are in [0, maxval]; alpha == maxval means opaque.
struct MapImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t channels = 1;
  std::uint32_t maxval = 255;
  std::vector<std::uint16_t> samples;  ///< width * height * channels values
  bool hasAlpha() const { return channels == 2 || channels == 4; }
  std::uint16_t sample(std::uint32_t x, std::uint32_t row, std::uint32_t c) const {
    return samples[(std::size_t{row} * width + x) * channels + c];
  }
};

/// Decodes PGM/PPM or PNG bytes (format chosen by the magic bytes, not by the
/// file name); `source` names the input in error messages.
core::Result<MapImage> decodeMapImage(std::span<const std::uint8_t> bytes, std::string_view source,
                                      const ImageLimits& limits = {});

/// The header only (format, width, height, maxval, limits) of an image whose
/// first bytes are `head`: the loader checks it before reading a large file
/// whole. An error for exactly the cases decodeMapImage refuses by header;
/// a header longer than `head` is reported as truncated.
core::Result<void> checkMapImageHeader(std::span<const std::uint8_t> head, std::string_view source,
                                       const ImageLimits& limits = {});
/// checkMapImageHeader for Netpbm only.
core::Result<void> checkPnmHeader(std::span<const std::uint8_t> head, std::string_view source,
                                  const ImageLimits& limits = {});

/// Netpbm only (P2, P3, P5, P6).
core::Result<MapImage> decodePnm(std::span<const std::uint8_t> bytes, std::string_view source,
                                 const ImageLimits& limits = {});
/// PNG only.
core::Result<MapImage> decodePng(std::span<const std::uint8_t> bytes, std::string_view source,
                                 const ImageLimits& limits = {});

}  // namespace pecman::mapping
