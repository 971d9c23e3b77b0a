// Fuzz target onboard_config: onboard::app::parseConfig on any text
// (pecman-onboard --config, the .deb's /etc/pecman/onboard.yaml).
// Properties: never crashes or throws; an error names the source; an
// accepted config has a robot name and describe() works on it.
#include <string_view>

#include "onboard/app/config.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using pecman::fuzz::fuzzCheck;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto c = pecman::onboard::app::parseConfig(text, "fuzz-onboard.yaml");
  if (!c) {
    fuzzCheck(c.error().message.rfind("fuzz-onboard.yaml", 0) == 0, "onboard config error does not name the source");
    return 0;
  }
  fuzzCheck(!c->robot.empty(), "accepted an onboard config without a robot name");
  fuzzCheck(!pecman::onboard::app::describe(*c).empty(), "describe() is empty");
  return 0;
}
