// Fuzz target map_image_deep: map_image's properties (map_image_check.hpp) on
// images up to 2^14 pixels (256 a side), the limits map_image had before it
// was capped at 2^10 for speed. Seeds: tests/fuzz/corpus/map_image.
#include "tests/fuzz/map_image_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pecman::fuzz::checkMapImage(data, size, std::uint64_t{1} << 14);
  return 0;
}
