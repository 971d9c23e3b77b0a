// The shape every PECMAN fuzz target has: one libFuzzer entry point per
// executable, plus the property check the targets use.
//
// A target's LLVMFuzzerTestOneInput must accept ANY bytes (empty included)
// and return 0. It fails only by crashing, by a sanitizer report, or by
// fuzzCheck: a property the code under test promises (a round trip, "an
// accepted value is finite") does not hold. The same function runs under
// libFuzzer (clang, `pecman fuzz`) and under replay_main.cpp (any compiler,
// the `fuzz` ctest label, which replays the corpora and regression inputs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace pecman::fuzz {

/// Aborts (a finding) when `ok` is false; `what` names the broken promise.
inline void fuzzCheck(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "pecman fuzz: property violated: %s\n", what);
  std::abort();
}

}  // namespace pecman::fuzz
