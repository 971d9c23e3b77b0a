#include "onboard/app/heap.hpp"

#include <malloc.h>

namespace pecman::onboard::app {

bool fixMmapThreshold(std::size_t bytes) {
  return ::mallopt(M_MMAP_THRESHOLD, static_cast<int>(bytes)) == 1;
}

}  // namespace pecman::onboard::app
