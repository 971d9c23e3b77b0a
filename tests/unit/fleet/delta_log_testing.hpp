// Test helper: every new entry of a DeltaLog cursor (copies), and the
// snapshot walls of a new or evicted cursor.
#pragma once

#include <vector>

#include "central/fleet/delta_log.hpp"

namespace pecman::fleet::testing {

struct ReadAll {
  std::vector<core::Segment> snapshot;
  std::vector<WallDelta> entries;
  DeltaLog::ReadReport report;
};

inline ReadAll readAll(DeltaLog::Cursor& c) {
  ReadAll out;
  out.report =
      c.read([&](std::span<const core::Segment> w) { out.snapshot.assign(w.begin(), w.end()); },
             [&](const WallDelta& d) { out.entries.push_back(d); });
  return out;
}

inline std::vector<WallDelta> readEntries(DeltaLog::Cursor& c) {
  return readAll(c).entries;
}

}  // namespace pecman::fleet::testing
