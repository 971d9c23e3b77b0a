// DeltaLog: the map-delta log from the ingest thread to every planner (and the
// coordinator), the server's one lock-free structure.
//
// Design (single writer, many readers, each with its own cursor):
//   - an unbounded, append-only log of immutable WallDelta entries, stored in
//     fixed-size blocks of kBlockSize entries linked by atomic `next`
//     pointers; blocks are never moved or freed while the log lives;
//   - the writer fills entry i completely, links a new block first when i
//     starts one, then publishes with published_.store(i + 1, release);
//   - a reader acquires published_ and reads entries below it; everything
//     the writer did before that store (the entry, the block link) is
//     visible. Entries are never written again after publication, so readers
//     need no lock, never block the writer and never block each other.
//   - a cursor caches the last published_ it saw and reloads it only when it
//     has read up to it (as SPSCQueue caches the opposite index), and each
//     entry has its own 64-byte line: a reader that is catching up does not
//     pull the writer's cache lines away entry by entry.
// Overflow policy: none is needed for correctness: a reader that falls
// behind only has more to read, and never loses a delta (no wrap, no resync
// path to get wrong). Memory is bounded by what the fleet can discover: each
// entry holds wall portions no earlier entry covered, so the log is as big as
// the fleet's known walls, which every planner holds anyway. A hard cap
// (max_entries) turns a runaway producer into a loud append() error instead
// of unbounded growth; nothing already in the log is affected by it.
// Thread safety: append() from ONE thread only; cursor(), size() and every
// Cursor (one per reading thread) from any thread; destroy the log only
// after every reader is done. No mutex, no allocation on the reader side.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "shared/core/geometry.hpp"
#include "shared/core/result.hpp"

namespace pecman::fleet {

/// New walls found in one robot's map, in the shared planning frame [m].
struct WallDelta {
  int source = -1;                    ///< robot index (config order)
  std::uint64_t seq = 0;              ///< position in the log (0, 1, 2, ...)
  std::vector<core::Segment> walls;
};

class DeltaLog {
 public:
  static constexpr std::size_t kBlockSize = 256;
  static constexpr std::uint64_t kDefaultMaxEntries = std::uint64_t{1} << 22;

  explicit DeltaLog(std::uint64_t max_entries = kDefaultMaxEntries);
  ~DeltaLog();
  DeltaLog(const DeltaLog&) = delete;
  DeltaLog& operator=(const DeltaLog&) = delete;

  /// Writer thread only. Appends and publishes a delta; returns its seq.
  /// Error (nothing appended) once max_entries entries exist.
  core::Result<std::uint64_t> append(int source, std::vector<core::Segment> walls);

  /// Published entries (any thread).
  std::uint64_t size() const { return published_.load(std::memory_order_acquire); }
  std::uint64_t maxEntries() const { return max_entries_; }

  /// A reader's position. Not shared between threads (one per reader).
  class Cursor {
   public:
    /// The next published entry (then the cursor moves past it), or nullptr
    /// if the reader has seen everything published so far. The entry stays
    /// valid and unchanged for the log's lifetime.
    const WallDelta* next();
    /// Entries read so far (= seq of the next one).
    std::uint64_t position() const { return index_; }
    /// Published entries not read yet.
    std::uint64_t lag() const { return log_->size() - index_; }

   private:
    friend class DeltaLog;
    Cursor(const DeltaLog* log, const void* block) : log_(log), block_(block) {}
    const DeltaLog* log_;
    const void* block_;  // the block holding entry index_ (or its predecessor at a boundary)
    std::uint64_t index_ = 0;
    std::uint64_t limit_ = 0;  // published_ as last seen
  };

  /// A cursor at the start of the log (it reads every entry ever appended).
  Cursor cursor() const { return Cursor(this, head_); }

 private:
  struct alignas(64) Slot {
    WallDelta delta;
  };
  struct Block {
    std::array<Slot, kBlockSize> entries;
    std::atomic<Block*> next{nullptr};
  };
  friend class Cursor;

  Block* head_;
  Block* tail_;                 // writer only
  std::uint64_t written_ = 0;   // writer only
  std::uint64_t max_entries_;
  alignas(64) std::atomic<std::uint64_t> published_{0};
};

}  // namespace pecman::fleet
