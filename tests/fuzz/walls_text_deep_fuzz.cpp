// Fuzz target walls_text_deep: walls_text's properties (walls_text_check.hpp)
// with the grid cell every loader uses (1 m, loadWallsFile's default), so
// the WallMap index is allocated and every wall registered in its cells as
// pecman-sim --walls and pecman-world do it (up to WallMap::kMaxCells: ~2 s
// per input under ASan for large bounds). Seeds: tests/fuzz/corpus/walls_text.
#include "tests/fuzz/walls_text_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pecman::fuzz::checkWallsText(data, size, 1.0);
  return 0;
}
