#include "shared/can/can_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace pecman::can {
namespace {

TEST(CanFrame, CandumpRoundTrip) {
  CanFrame f = makeFrame(0x123, 4);
  f.data = {0xDE, 0xAD, 0xBE, 0xEF};
  EXPECT_EQ(formatCandump(f), "123#DEADBEEF");
  EXPECT_EQ(*parseCandump("123#DEADBEEF"), f);
  CanFrame e = makeFrame(0x1ABCDEF0, 0);
  e.extended = true;
  EXPECT_EQ(formatCandump(e), "1ABCDEF0#");
  EXPECT_EQ(*parseCandump("1ABCDEF0#"), e);
}

TEST(CanFrame, CandumpErrorsNameTheProblem) {
  for (const char* bad : {"123", "12#00", "800#00", "123#0", "123#GG", "123#R",
                          "123#000000000000000000"}) {
    const auto r = parseCandump(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find(bad), std::string::npos);
  }
}

TEST(CanFrame, EqualityIgnoresBytesBeyondDlc) {
  CanFrame a = makeFrame(0x10, 2), b = makeFrame(0x10, 2);
  a.data[5] = 9;
  EXPECT_EQ(a, b);
  b.data[1] = 1;
  EXPECT_FALSE(a == b);
}

TEST(CanFrame, FixedPointSaturates) {
  EXPECT_EQ(toFixed16(1.006, 0.01), 101);
  EXPECT_EQ(toFixed16(-400.0, 0.01), -32768);
  EXPECT_EQ(toFixed32(-1e300, 1e-4), INT32_MIN);
  EXPECT_EQ(toFixed32(NAN, 1e-4), 0);
}

}  // namespace
}  // namespace pecman::can
