// Fuzz target world_config: world::parseWorldConfig on any text
// (pecman-world --config). parseWorldConfig only resolves paths, it reads no
// file, so any text is safe to feed. Properties: never crashes or throws; an
// error names the source; an accepted config has >= 1 robot.
#include <string_view>

#include "tools/world/world_config.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using pecman::fuzz::fuzzCheck;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto c = pecman::world::parseWorldConfig(text, "fuzz-world.yaml", "/nonexistent");
  if (!c) {
    fuzzCheck(c.error().message.rfind("fuzz-world.yaml", 0) == 0, "world config error does not name the source");
    return 0;
  }
  fuzzCheck(!c->robots.empty(), "accepted a world config without robots");
  return 0;
}
