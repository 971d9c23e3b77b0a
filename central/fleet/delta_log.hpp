// DeltaLog: the map-delta log from the ingest thread to every planner (and the
// coordinator), the server's one lock-free structure on its read path.
//
// Design (single writer, many readers, each with its own registered cursor):
//   - a log of immutable WallDelta entries in fixed-size blocks of kBlockSize
//     entries linked by atomic `next` pointers; the writer links the next
//     block when it writes a block's last entry (before publishing it), so a
//     reader's block pointer always holds the entry it reads next;
//   - the writer fills entry i completely, then publishes with
//     published_.store(i + 1, release); a reader acquires published_ and
//     reads entries below it. Entries are never written again after
//     publication: readers take no lock, never block the writer or each other;
//   - a cursor caches the last published_ it saw and reloads it only when it
//     has read up to it (as SPSCQueue caches the opposite index), and each
//     entry has its own 64-byte line.
// Bounded memory (trimming): every cursor owns a slot with its position
// (entries it will never touch again, stored with release at the end of each
// read). Once per block the writer frees the blocks every cursor has passed
// and folds their walls into the base: the walls of all trimmed entries,
// once each (per source: walls new to the fleet, and walls new only to that
// source's planner in independent mode). So the log holds the known walls
// (base) plus at most ~capacity entries, whatever the fleet runs for.
// A full log (a cursor more than capacity / 2 behind when the live entries
// reach capacity, e.g. a planner stuck in a long build) is loud and
// recoverable: that cursor is evicted (counted in Stats::evictions), its
// blocks freed, and its next read starts with a snapshot of the base (a
// resync, counted) and goes on with the live entries: nothing is lost, the
// writer never blocks and never refuses an append. A new cursor starts the
// same way (snapshot, then entries), so it also sees every wall.
// Eviction handshake (Dekker, seq_cst): a reader sets `busy` then loads
// `evicted`; the writer sets `evicted` then loads `busy`. If it sees `busy`, the
// reader may be reading blocks: its position still pins them this round.
// Otherwise the reader's next read sees `evicted` before touching a block.
// So a reader caught inside read() keeps its blocks that round: read
// callbacks must be short (copy the walls out; plan afterwards).
// The mutex guards only the slow paths: cursor registration, resync, and the
// writer's once-per-block trim; never a reader's ordinary read.
// Thread safety: append() from ONE thread only; cursor(), size(), stats()
// from any thread; each Cursor from one thread at a time. Destroy the log
// only after every cursor.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <utility>
#include <vector>

#include "shared/core/geometry.hpp"

namespace pecman::fleet {

/// New walls found in one robot's map, in the shared planning frame [m].
struct WallDelta {
  int source = -1;                   ///< robot index (config order)
  std::uint64_t seq = 0;             ///< position in the log (0, 1, 2, ...)
  std::vector<core::Segment> walls;  ///< new to `source`'s planner
  std::size_t fleet_new = 0;         ///< walls[0, fleet_new) are also new to the fleet
};

class DeltaLog {
  struct ReaderSlot;  // a cursor's position and handshake flags (delta_log.cpp)

 public:
  static constexpr std::size_t kBlockSize = 256;
  static constexpr std::uint64_t kDefaultCapacity = std::uint64_t{1} << 14;
  /// Cursor filter: every delta's walls new to the fleet (shared mode, coordinator).
  static constexpr int kFleet = -1;

  /// `capacity`: live (untrimmed) entries before lagging cursors are evicted;
  /// at least two blocks (smaller values are raised to that).
  explicit DeltaLog(std::uint64_t capacity = kDefaultCapacity);
  ~DeltaLog();
  DeltaLog(const DeltaLog&) = delete;
  DeltaLog& operator=(const DeltaLog&) = delete;

  /// Writer thread only. Appends and publishes a delta; returns its seq.
  /// walls[0, fleet_new) are new to the fleet (default: all of them).
  std::uint64_t append(int source, std::vector<core::Segment> walls,
                       std::size_t fleet_new = SIZE_MAX);

  /// Published entries (any thread).
  std::uint64_t size() const { return published_.load(std::memory_order_acquire); }
  std::uint64_t capacity() const { return capacity_; }

  struct Stats {
    std::uint64_t published = 0;   ///< entries appended
    std::uint64_t trimmed = 0;     ///< entries freed (folded into the base)
    std::uint64_t blocks = 0;      ///< blocks allocated now
    std::uint64_t base_walls = 0;  ///< walls in the base
    std::uint64_t evictions = 0;   ///< cursors evicted for lagging (full log)
    std::uint64_t resyncs = 0;     ///< reads that started from a snapshot after an eviction
  };
  Stats stats() const;  ///< any thread

  class Cursor;
  /// What one Cursor::read() did.
  struct ReadReport {
    std::size_t entries = 0;  ///< entries passed to on_entry
    bool snapshot = false;    ///< on_snapshot was called (a new or an evicted cursor)
    bool evicted = false;     ///< ... because this cursor had been evicted
  };

  /// A reader's position and slot. Movable, not shared between threads.
  class Cursor {
   public:
    Cursor(Cursor&& o) noexcept;
    Cursor& operator=(Cursor&& o) noexcept;
    Cursor(const Cursor&) = delete;
    Cursor& operator=(const Cursor&) = delete;
    ~Cursor();

    /// Reads what is new for this cursor's filter. A new or evicted cursor
    /// first gets on_snapshot(span<const Segment>): every wall of the trimmed
    /// entries (kFleet: walls new to the fleet; a source s: s's walls).
    /// Then on_entry(const WallDelta&) per new entry in order (kFleet: every
    /// entry, read only walls[0, fleet_new); s: entries of source s).
    /// References are valid during the callback only.
    template <class OnSnapshot, class OnEntry>
    ReadReport read(OnSnapshot&& on_snapshot, OnEntry&& on_entry);

    /// Entries passed so far (= seq of the next one).
    std::uint64_t position() const { return index_; }
    /// Published entries not read yet.
    std::uint64_t lag() const { return log_->size() - index_; }
    int filter() const { return filter_; }
    /// The walls of `d` this cursor's filter wants (kFleet: walls[0, fleet_new)).
    std::span<const core::Segment> wallsOf(const WallDelta& d) const {
      return filter_ == kFleet ? std::span<const core::Segment>(d.walls).first(d.fleet_new)
                               : std::span<const core::Segment>(d.walls);
    }

   private:
    friend class DeltaLog;
    Cursor(DeltaLog* log, ReaderSlot* slot, int filter) : log_(log), slot_(slot), filter_(filter) {}
    bool enter();                  // false: evicted or new (resync first)
    void resync(ReadReport& rep);  // mutex: snapshot into scratch_, position = first live entry
    const WallDelta* step();       // the next published entry, or nullptr
    void leave();
    void release();  // frees the slot (mutex)
    DeltaLog* log_;
    ReaderSlot* slot_;  // nullptr once moved from
    int filter_;
    bool synced_ = false;          // read a snapshot once (a later one is a resync)
    const void* block_ = nullptr;  // the block holding entry index_
    std::uint64_t index_ = 0;
    std::uint64_t limit_ = 0;             // published_ as last seen
    std::vector<core::Segment> scratch_;  // snapshot (resync path only)
  };

  /// A new cursor (any thread). filter: kFleet, or a source (robot index).
  Cursor cursor(int filter = kFleet);

 private:
  struct alignas(64) Slot {
    WallDelta delta;
  };
  struct Block {
    std::array<Slot, kBlockSize> entries;
    std::atomic<Block*> next{nullptr};
  };
  friend class Cursor;

  void maintain();  // writer, mutex held: trim, evict laggards, trim again
  std::uint64_t pinnedFrom(std::uint64_t evict_below);
  void trimTo(std::uint64_t upto);
  void snapshot(int filter, std::vector<core::Segment>& out) const;

  std::uint64_t capacity_;
  Block* tail_;                // writer only
  std::uint64_t written_ = 0;  // writer only
  alignas(64) std::atomic<std::uint64_t> published_{0};
  alignas(64) mutable std::mutex mu_;                 // slow paths (see the design comment)
  Block* head_;                                       // first live block (entry base_seq_); mu_
  std::uint64_t base_seq_ = 0;                        // first live entry; mu_
  std::vector<std::unique_ptr<ReaderSlot>> readers_;  // mu_
  // Base, per source: walls new to the fleet, walls new to that source only.
  std::vector<std::vector<core::Segment>> base_fleet_, base_own_;  // mu_
  std::atomic<std::uint64_t> trimmed_{0}, blocks_{1}, base_walls_{0}, evictions_{0}, resyncs_{0};
};

template <class OnSnapshot, class OnEntry>
DeltaLog::ReadReport DeltaLog::Cursor::read(OnSnapshot&& on_snapshot, OnEntry&& on_entry) {
  ReadReport rep;
  if (!enter()) {
    resync(rep);
    on_snapshot(std::span<const core::Segment>(scratch_));
  }
  while (const WallDelta* d = step()) {
    if (filter_ != kFleet && d->source != filter_) continue;
    on_entry(*d);
    ++rep.entries;
  }
  leave();
  return rep;
}

}  // namespace pecman::fleet
