// Keeps pecman-onboard's resident memory flat (issue 21: onboard RSS <= 16 MiB).
//
// glibc raises its mmap threshold each time a large mmap-ed block is freed
// (up to 32 MiB), so after Cyclone DDS frees its first 1 MiB receive buffer
// every later one is carved from a per-thread malloc arena that grows and
// seldom shrinks: two arenas of ~2.7 MB each in a 4-robot soak, onboard RSS
// 15-17 MB. A fixed threshold keeps every block >= 128 KiB an mmap of its
// own, returned to the kernel on free (measured: RSS 11 MB, RssAnon 3.4 MB
// instead of 7.7 MB; docs/ONBOARD.md "Memory and allocation").
#pragma once

#include <cstddef>

namespace pecman::onboard::app {

/// The fixed threshold: glibc's initial default.
inline constexpr std::size_t kMmapThreshold = 128 * 1024;

/// Fixes malloc's mmap threshold at `bytes` (disables glibc's dynamic
/// threshold). Call before the threads start. False if malloc refused (a
/// non-glibc allocator: nothing changes).
bool fixMmapThreshold(std::size_t bytes = kMmapThreshold);

}  // namespace pecman::onboard::app
