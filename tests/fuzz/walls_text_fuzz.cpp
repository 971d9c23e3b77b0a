// Fuzz target walls_text: core::parseWalls on any text (the walls format of
// pecman-sim --walls, pecman-world world.walls, pecman-map2walls output),
// properties in walls_text_check.hpp.
//
// The grid cell is kMaxMapExtent, so the WallMap index has at most 2 x 2
// cells whatever the bounds: with the loaders' 1 m cell a 17-byte
// "bounds 1e4 10000" allocates WallMap::kMaxCells (4 Mi) cell lists, about
// 100 MB, and the run spends its time in memset and page faults (56 exec/s
// in the 2026-12-13 campaign). The cell size does not change what is parsed,
// accepted or formatted; walls_text_deep fuzzes the 1 m grid.
#include "tests/fuzz/walls_text_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pecman::fuzz::checkWallsText(data, size, pecman::core::kMaxMapExtent);
  return 0;
}
