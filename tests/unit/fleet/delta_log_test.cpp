// DeltaLog: single-thread semantics, block boundaries, late and lagging
// readers (never lose a delta), the cap, and a many-reader stress test that
// ThreadSanitizer checks (build with -DPECMAN_SANITIZE=thread).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "central/fleet/delta_log.hpp"

namespace pecman::fleet {
namespace {

std::vector<core::Segment> wallsFor(std::uint64_t k) {
  // k-dependent content, so a reader can check it got exactly entry k.
  std::vector<core::Segment> w(1 + k % 3);
  for (std::size_t j = 0; j < w.size(); ++j) {
    w[j] = core::Segment{core::Vec2(static_cast<double>(k), static_cast<double>(j)), core::Vec2(0.0, 1.0)};
  }
  return w;
}

bool matches(const WallDelta& d, std::uint64_t k) {
  const auto w = wallsFor(k);
  if (d.seq != k || d.source != static_cast<int>(k % 4) || d.walls.size() != w.size()) return false;
  for (std::size_t j = 0; j < w.size(); ++j) {
    if (d.walls[j].a != w[j].a) return false;
  }
  return true;
}

TEST(DeltaLog, EmptyLogHasNothingToRead) {
  DeltaLog log;
  auto c = log.cursor();
  EXPECT_EQ(log.size(), 0u);
  EXPECT_EQ(c.next(), nullptr);
  EXPECT_EQ(c.position(), 0u);
  EXPECT_EQ(c.lag(), 0u);
}

TEST(DeltaLog, ReaderSeesEveryEntryInOrderAcrossBlocks) {
  DeltaLog log;
  auto c = log.cursor();
  const std::uint64_t n = 3 * DeltaLog::kBlockSize + 7;
  for (std::uint64_t k = 0; k < n; ++k) {
    auto seq = log.append(static_cast<int>(k % 4), wallsFor(k));
    ASSERT_TRUE(seq.ok());
    EXPECT_EQ(*seq, k);
    // Interleave reads with writes, including right at block boundaries.
    if (k % 5 == 0) {
      while (const WallDelta* d = c.next()) ASSERT_TRUE(matches(*d, c.position() - 1));
    }
  }
  while (const WallDelta* d = c.next()) ASSERT_TRUE(matches(*d, c.position() - 1));
  EXPECT_EQ(c.position(), n);
  EXPECT_EQ(c.next(), nullptr);
  EXPECT_EQ(log.size(), n);
}

TEST(DeltaLog, LateReaderGetsTheWholeHistory) {
  DeltaLog log;
  const std::uint64_t n = 2 * DeltaLog::kBlockSize;  // ends exactly on a block boundary
  for (std::uint64_t k = 0; k < n; ++k) ASSERT_TRUE(log.append(static_cast<int>(k % 4), wallsFor(k)).ok());
  auto late = log.cursor();
  EXPECT_EQ(late.lag(), n);
  std::uint64_t k = 0;
  while (const WallDelta* d = late.next()) ASSERT_TRUE(matches(*d, k++));
  EXPECT_EQ(k, n);
  // The next append starts a new block; the cursor parked at the boundary follows it.
  ASSERT_TRUE(log.append(static_cast<int>(n % 4), wallsFor(n)).ok());
  const WallDelta* d = late.next();
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(matches(*d, n));
}

TEST(DeltaLog, ReadersAreIndependent) {
  DeltaLog log;
  for (std::uint64_t k = 0; k < 10; ++k) ASSERT_TRUE(log.append(static_cast<int>(k % 4), wallsFor(k)).ok());
  auto a = log.cursor();
  auto b = log.cursor();
  for (int i = 0; i < 10; ++i) ASSERT_NE(a.next(), nullptr);
  EXPECT_EQ(a.lag(), 0u);
  EXPECT_EQ(b.lag(), 10u);
  const WallDelta* d = b.next();
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->seq, 0u);
}

TEST(DeltaLog, FullLogRefusesLoudlyAndKeepsWhatItHas) {
  DeltaLog log(3);
  for (std::uint64_t k = 0; k < 3; ++k) ASSERT_TRUE(log.append(static_cast<int>(k % 4), wallsFor(k)).ok());
  auto r = log.append(1, wallsFor(3));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("full"), std::string::npos);
  EXPECT_NE(r.error().message.find("robot 1"), std::string::npos);
  EXPECT_EQ(log.size(), 3u);
  auto c = log.cursor();
  std::uint64_t k = 0;
  while (const WallDelta* d = c.next()) EXPECT_TRUE(matches(*d, k++));
  EXPECT_EQ(k, 3u);
}

// One writer, many readers reading concurrently, some deliberately slow
// (they fall far behind: every one must still see every entry, in order).
TEST(DeltaLog, StressManyReadersNeverLoseADelta) {
  constexpr int kReaders = 12;
  constexpr std::uint64_t kEntries = 20000;
  DeltaLog log;
  std::atomic<bool> done{false};
  std::vector<std::uint64_t> seen(kReaders, 0);
  std::vector<std::uint64_t> bad(kReaders, 0);
  std::vector<std::thread> readers;
  for (int r = 0; r < kReaders; ++r) {
    readers.emplace_back([&, r] {
      auto c = log.cursor();
      std::uint64_t expect = 0;
      for (;;) {
        const bool finished = done.load(std::memory_order_acquire);
        int burst = 0;
        while (const WallDelta* d = c.next()) {
          if (!matches(*d, expect)) ++bad[static_cast<std::size_t>(r)];
          ++expect;
          if (r % 3 == 0 && ++burst == 64) {
            std::this_thread::yield();  // a slow reader
            burst = 0;
          }
        }
        if (finished) break;
        std::this_thread::yield();
      }
      seen[static_cast<std::size_t>(r)] = expect;
    });
  }
  for (std::uint64_t k = 0; k < kEntries; ++k) {
    ASSERT_TRUE(log.append(static_cast<int>(k % 4), wallsFor(k)).ok());
  }
  done.store(true, std::memory_order_release);
  for (auto& t : readers) t.join();
  for (int r = 0; r < kReaders; ++r) {
    EXPECT_EQ(seen[static_cast<std::size_t>(r)], kEntries) << "reader " << r;
    EXPECT_EQ(bad[static_cast<std::size_t>(r)], 0u) << "reader " << r;
  }
}

}  // namespace
}  // namespace pecman::fleet
