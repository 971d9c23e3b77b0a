// Fuzz target candump: parseCandump on any text ("123#DEADBEEF").
// Properties: never crashes; an accepted frame is well formed and
// formatCandump(f) parses back to f, and formats again to the same text.
#include <string_view>

#include "shared/can/can_frame.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pecman::can;
  using pecman::fuzz::fuzzCheck;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto f = parseCandump(text);
  if (!f) {
    fuzzCheck(!f.error().message.empty(), "parseCandump error without a message");
    return 0;
  }
  fuzzCheck(f->wellFormed(), "parseCandump accepted a frame that is not well formed");
  const std::string s = formatCandump(*f);
  const auto g = parseCandump(s);
  fuzzCheck(g.ok() && *g == *f, "formatCandump output does not parse back to the frame");
  fuzzCheck(formatCandump(*g) == s, "formatCandump is not stable");
  return 0;
}
