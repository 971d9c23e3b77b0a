// DeltaLog: single-thread semantics, block boundaries, late readers
// (snapshot + entries), the memory bound with advancing cursors, a full log
// (the laggard is evicted and catches up from a snapshot, nothing lost),
// source filters, and a many-reader stress test with trimming and evictions
// that ThreadSanitizer checks (build with -DPECMAN_SANITIZE=thread).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "central/fleet/delta_log.hpp"
#include "tests/unit/fleet/delta_log_testing.hpp"

namespace pecman::fleet {
namespace {

using testing::readAll;
using testing::readEntries;
constexpr std::uint64_t kBlock = DeltaLog::kBlockSize;

std::vector<core::Segment> wallsFor(std::uint64_t k) {
  // k-dependent content (a.x = k), so a reader can check it got exactly entry k.
  std::vector<core::Segment> w(1 + k % 3);
  for (std::size_t j = 0; j < w.size(); ++j) {
    w[j] = core::Segment{core::Vec2(static_cast<double>(k), static_cast<double>(j)),
                         core::Vec2(0.0, 1.0)};
  }
  return w;
}

std::size_t wallsBefore(std::uint64_t n) {
  std::size_t total = 0;
  for (std::uint64_t k = 0; k < n; ++k) total += wallsFor(k).size();
  return total;
}

bool matches(const WallDelta& d, std::uint64_t k) {
  const auto w = wallsFor(k);
  if (d.seq != k || d.source != static_cast<int>(k % 4) || d.walls.size() != w.size()) return false;
  for (std::size_t j = 0; j < w.size(); ++j) {
    if (d.walls[j].a != w[j].a) return false;
  }
  return true;
}

void appendRange(DeltaLog& log, std::uint64_t from, std::uint64_t to) {
  for (std::uint64_t k = from; k < to; ++k)
    ASSERT_EQ(log.append(static_cast<int>(k % 4), wallsFor(k)), k);
}

// Marks every entry index k whose walls (a.x = k, a.y = j) a reader received.
void cover(std::vector<int>& seen, std::span<const core::Segment> walls) {
  for (const auto& s : walls)
    seen[static_cast<std::size_t>(s.a.x())] |= 1 << static_cast<int>(s.a.y());
}

bool coversAll(const std::vector<int>& seen) {
  for (std::uint64_t k = 0; k < seen.size(); ++k) {
    if (seen[k] != (1 << wallsFor(k).size()) - 1) return false;
  }
  return true;
}

TEST(DeltaLog, EmptyLogHasNothingToRead) {
  DeltaLog log;
  auto c = log.cursor();
  EXPECT_EQ(log.size(), 0u);
  const auto first = readAll(c);
  EXPECT_TRUE(first.report.snapshot);  // a new cursor starts from the (empty) base
  EXPECT_FALSE(first.report.evicted);
  EXPECT_TRUE(first.snapshot.empty());
  EXPECT_TRUE(first.entries.empty());
  const auto second = readAll(c);
  EXPECT_FALSE(second.report.snapshot);
  EXPECT_EQ(c.position(), 0u);
  EXPECT_EQ(c.lag(), 0u);
}

TEST(DeltaLog, ReaderSeesEveryEntryInOrderAcrossBlocks) {
  DeltaLog log;
  auto c = log.cursor();
  (void)readAll(c);  // registered from the start: it gets entries, never a snapshot
  const std::uint64_t n = 3 * kBlock + 7;
  std::uint64_t expect = 0;
  auto check = [&] {
    const auto r = readAll(c);
    EXPECT_TRUE(r.snapshot.empty());
    for (const auto& d : r.entries) ASSERT_TRUE(matches(d, expect++));
  };
  for (std::uint64_t k = 0; k < n; ++k) {
    ASSERT_EQ(log.append(static_cast<int>(k % 4), wallsFor(k)), k);
    if (k % 5 == 0 || k % kBlock == kBlock - 1) check();  // including right at block boundaries
  }
  check();
  EXPECT_EQ(expect, n);
  EXPECT_EQ(c.position(), n);
  EXPECT_EQ(log.size(), n);
}

TEST(DeltaLog, LateReaderGetsEveryWallAsSnapshotThenEntries) {
  DeltaLog log;
  const std::uint64_t n = 2 * kBlock + 7;
  appendRange(log, 0, n);
  // Nobody was reading: every full block was folded into the base.
  EXPECT_EQ(log.stats().trimmed, 2 * kBlock);
  EXPECT_EQ(log.stats().blocks, 1u);
  auto late = log.cursor();
  EXPECT_EQ(late.lag(), n);
  const auto r = readAll(late);
  EXPECT_TRUE(r.report.snapshot);
  EXPECT_FALSE(r.report.evicted);
  EXPECT_EQ(r.snapshot.size(), wallsBefore(2 * kBlock));
  ASSERT_EQ(r.entries.size(), 7u);
  for (std::uint64_t k = 0; k < 7; ++k) EXPECT_TRUE(matches(r.entries[k], 2 * kBlock + k));
  std::vector<int> seen(n, 0);
  cover(seen, r.snapshot);
  for (const auto& d : r.entries) cover(seen, d.walls);
  EXPECT_TRUE(coversAll(seen));
}

TEST(DeltaLog, ReadersAreIndependent) {
  DeltaLog log;
  auto a = log.cursor();
  auto b = log.cursor();
  appendRange(log, 0, 10);
  EXPECT_EQ(readEntries(a).size(), 10u);
  EXPECT_EQ(a.lag(), 0u);
  EXPECT_EQ(b.lag(), 10u);
  const auto e = readEntries(b);
  ASSERT_EQ(e.size(), 10u);
  EXPECT_EQ(e[0].seq, 0u);
}

TEST(DeltaLog, MemoryStaysBoundedWhileCursorsAdvance) {
  DeltaLog log;
  auto a = log.cursor();
  auto b = log.cursor();
  const std::uint64_t n = 100 * kBlock;
  std::uint64_t read_a = 0, read_b = 0, max_blocks = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    ASSERT_EQ(log.append(static_cast<int>(k % 4), wallsFor(k)), k);
    if (k % 10 == 0) read_a += readEntries(a).size();
    if (k % 97 == 0) read_b += readEntries(b).size();
    max_blocks = std::max(max_blocks, log.stats().blocks);
  }
  read_a += readEntries(a).size();
  read_b += readEntries(b).size();
  EXPECT_EQ(read_a, n);
  EXPECT_EQ(read_b, n);
  // The old log kept all 100 blocks; this one frees each block both passed.
  EXPECT_LE(max_blocks, 3u);
  const DeltaLog::Stats s = log.stats();
  EXPECT_GE(s.trimmed, n - 2 * kBlock);
  EXPECT_EQ(s.base_walls, wallsBefore(s.trimmed));
  EXPECT_EQ(s.evictions, 0u);
}

TEST(DeltaLog, FullLogEvictsTheLaggardWhichCatchesUpWithoutLosingAWall) {
  DeltaLog log(2 * kBlock);  // the smallest capacity
  auto fast = log.cursor();
  auto slow = log.cursor();
  const std::uint64_t n = 20 * kBlock + 3;
  std::vector<int> seen(n, 0);
  std::uint64_t fast_next = 0, max_blocks = 0;
  appendRange(log, 0, 10);
  for (const auto& d : readEntries(slow)) cover(seen, d.walls);  // then it stops reading
  for (std::uint64_t k = 10; k < n; ++k) {
    ASSERT_EQ(log.append(static_cast<int>(k % 4), wallsFor(k)), k);  // never refused
    if (k % 7 == 0) {
      for (const auto& d : readEntries(fast)) ASSERT_TRUE(matches(d, fast_next++));
    }
    max_blocks = std::max(max_blocks, log.stats().blocks);
  }
  const DeltaLog::Stats s = log.stats();
  EXPECT_EQ(s.evictions, 1u);                          // counted, once
  EXPECT_LE(max_blocks, log.capacity() / kBlock + 2);  // bounded despite the laggard
  const auto r = readAll(slow);
  EXPECT_TRUE(r.report.snapshot);
  EXPECT_TRUE(r.report.evicted);
  EXPECT_EQ(log.stats().resyncs, 1u);
  cover(seen, r.snapshot);
  for (const auto& d : r.entries) cover(seen, d.walls);
  EXPECT_TRUE(coversAll(seen));
  // Back in step: the next read is ordinary, and the fast reader never noticed.
  appendRange(log, n, n + 1);
  const auto again = readAll(slow);
  EXPECT_FALSE(again.report.snapshot);
  ASSERT_EQ(again.entries.size(), 1u);
  EXPECT_TRUE(matches(again.entries[0], n));
  for (const auto& d : readEntries(fast)) ASSERT_TRUE(matches(d, fast_next++));
  EXPECT_EQ(fast_next, n + 1);
}

TEST(DeltaLog, SourceFilterAndFleetNewWalls) {
  DeltaLog log;
  // Three walls each; the first `fleet_new` are new to the fleet.
  for (std::uint64_t k = 0; k < 2 * kBlock + 4; ++k) {
    std::vector<core::Segment> w(
        3, core::Segment{core::Vec2(static_cast<double>(k), 0.0), core::Vec2(0.0, 1.0)});
    (void)log.append(static_cast<int>(k % 2), std::move(w), k % 2 == 0 ? 3 : 1);
  }
  auto src1 = log.cursor(1);
  auto fleet = log.cursor(DeltaLog::kFleet);
  std::size_t own = 0, fleet_walls = 0;
  const auto r1 = src1.read([&](std::span<const core::Segment> w) { own += w.size(); },
                            [&](const WallDelta& d) {
                              EXPECT_EQ(d.source, 1);
                              own += src1.wallsOf(d).size();
                            });
  (void)fleet.read([&](std::span<const core::Segment> w) { fleet_walls += w.size(); },
                   [&](const WallDelta& d) { fleet_walls += fleet.wallsOf(d).size(); });
  const std::size_t per_source = kBlock + 2;  // entries of each source
  EXPECT_EQ(r1.entries, 2u);                  // the live ones; the rest came as the snapshot
  EXPECT_EQ(own, 3 * per_source);
  EXPECT_EQ(fleet_walls, 3 * per_source + 1 * per_source);
}

TEST(DeltaLog, MovedCursorKeepsItsPlaceAndSlot) {
  DeltaLog log;
  auto a = log.cursor();
  appendRange(log, 0, 3);
  ASSERT_EQ(readEntries(a).size(), 3u);
  DeltaLog::Cursor b = std::move(a);
  appendRange(log, 3, 3 * kBlock);
  const auto e = readEntries(b);
  ASSERT_EQ(e.size(), 3 * kBlock - 3);
  EXPECT_TRUE(matches(e[0], 3));
  EXPECT_EQ(log.stats().evictions, 0u);
}

// One writer, many readers reading concurrently, some deliberately slow on a
// small log (they are evicted and catch up): every reader ends with every
// wall; readers read entries in order; trimming and eviction race the reads.
TEST(DeltaLog, StressManyReadersNeverLoseAWall) {
  constexpr int kReaders = 12;
  constexpr std::uint64_t kEntries = 20000;
  DeltaLog log(4 * kBlock);
  std::atomic<bool> done{false};
  std::vector<std::uint64_t> bad(kReaders, 0);
  std::vector<char> complete(kReaders, 0);
  std::vector<std::thread> readers;
  for (int r = 0; r < kReaders; ++r) {
    readers.emplace_back([&, r] {
      auto c = log.cursor();
      std::vector<int> seen(kEntries, 0);
      std::uint64_t& errors = bad[static_cast<std::size_t>(r)];
      std::uint64_t expect = 0;  // the position after the previous read
      for (;;) {
        const bool finished = done.load(std::memory_order_acquire);
        int burst = 0;
        std::uint64_t first = kEntries, next = 0;
        const auto rep = c.read([&](std::span<const core::Segment> w) { cover(seen, w); },
                                [&](const WallDelta& d) {
                                  if (!matches(d, d.seq) || (first != kEntries && d.seq != next))
                                    ++errors;
                                  if (first == kEntries) first = d.seq;
                                  next = d.seq + 1;
                                  cover(seen, d.walls);
                                  if (r % 3 == 0 && ++burst == 64) {
                                    std::this_thread::yield();  // a slow reader
                                    burst = 0;
                                  }
                                });
        // In order across reads too, unless it was evicted (then it may start earlier).
        if (rep.entries > 0 && !rep.evicted && first != expect && !rep.snapshot) ++errors;
        expect = c.position();
        if (finished) break;
        std::this_thread::yield();
      }
      complete[static_cast<std::size_t>(r)] = coversAll(seen) ? 1 : 0;
    });
  }
  appendRange(log, 0, kEntries);
  done.store(true, std::memory_order_release);
  for (auto& t : readers) t.join();
  for (int r = 0; r < kReaders; ++r) {
    EXPECT_EQ(complete[static_cast<std::size_t>(r)], 1) << "reader " << r;
    EXPECT_EQ(bad[static_cast<std::size_t>(r)], 0u) << "reader " << r;
  }
  // Busy readers may pin blocks while they race the writer; once every
  // cursor is gone (slots released), the next block trims everything.
  appendRange(log, kEntries, kEntries + kBlock);
  EXPECT_LE(log.stats().blocks, 2u);
  EXPECT_GE(log.stats().trimmed, kEntries);
}

}  // namespace
}  // namespace pecman::fleet
