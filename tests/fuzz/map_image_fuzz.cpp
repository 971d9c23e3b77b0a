// Fuzz target map_image: map image bytes (PGM/PPM/PNG) -> occupancy grid ->
// wall segments, i.e. the pixel half of pecman-map2walls and of every map the
// central server or pecman-world loads, and the grid -> walls extraction the
// central server runs on every robot's /map. Input and properties:
// map_image_check.hpp.
//
// Images are limited to 2^10 pixels (256 a side): the time of a run goes
// into per-pixel work (imageToGrid's fillGrey and PixelRule, the page faults
// of the pixel buffers), which grows with the pixel count, and a 1 kB PNG
// inflates to the limit. map_image_deep runs the same properties up to 2^14.
#include "tests/fuzz/map_image_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pecman::fuzz::checkMapImage(data, size, std::uint64_t{1} << 10);
  return 0;
}
