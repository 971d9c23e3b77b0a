// pecman-sim corridor: placeholder until the corridor stress test lands
// (the Global King layer, issue 4). Exits with status 2 and says so.
#include <cstdio>

#include "tools/sim/commands.hpp"

namespace pecman::tools {

int cmdCorridor(int, char**) {
  std::fprintf(stderr, "pecman-sim corridor: not available in this build yet (Phase 4 King layer)\n");
  return 2;
}

}  // namespace pecman::tools
