// Fuzz target fleet_config: fleet::parseConfig on any text (pecman-central
// --config). Properties: never crashes or throws; an error names the source;
// an accepted config passes fleet::validate again and names >= 1 robot.
#include <string_view>

#include "central/fleet/config.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using pecman::fuzz::fuzzCheck;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto c = pecman::fleet::parseConfig(text, "fuzz-central.yaml");
  if (!c) {
    fuzzCheck(c.error().message.rfind("fuzz-central.yaml", 0) == 0, "central config error does not name the source");
    return 0;
  }
  fuzzCheck(pecman::fleet::validate(*c).ok(), "parseConfig accepted a config validate() rejects");
  fuzzCheck(!c->robots.empty(), "accepted a central config without robots");
  return 0;
}
