#include "onboard/core/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

namespace pecman::onboard {
namespace {

TEST(SpscRing, FullAndEmpty) {
  SpscRing<int, 4> r;
  int v = 0;
  EXPECT_FALSE(r.tryPop(v));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(r.tryPush(i));
  EXPECT_FALSE(r.tryPush(99));
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(r.tryPop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(r.tryPop(v));
}

TEST(SpscRing, TwoThreadsKeepOrderAndLoseNothingAccepted) {
  SpscRing<std::uint64_t, 64> r;
  constexpr std::uint64_t kN = 200000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kN; ++i) {
      while (!r.tryPush(i)) std::this_thread::yield();
    }
  });
  std::uint64_t expect = 0, v = 0;
  while (expect < kN) {
    if (r.tryPop(v)) {
      ASSERT_EQ(v, expect);
      ++expect;
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  EXPECT_FALSE(r.tryPop(v));
}

}  // namespace
}  // namespace pecman::onboard
