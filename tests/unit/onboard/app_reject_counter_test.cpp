// RejectCounter: every rejection counted, log lines rate-limited by time
// (passed in), not by count (the old rule logged only every 100th).
#include <gtest/gtest.h>

#include "onboard/app/reject_counter.hpp"

namespace pecman::onboard::app {
namespace {

TEST(RejectCounter, LogsTheFirstThenAtMostOncePerPeriodAndCountsAll) {
  RejectCounter c(5.0);
  EXPECT_TRUE(c.shouldLog(100.0));   // the first
  EXPECT_FALSE(c.shouldLog(100.1));  // a burst is counted, not logged
  EXPECT_FALSE(c.shouldLog(104.9));
  EXPECT_TRUE(c.shouldLog(105.0));  // a period later: logged, with the count
  EXPECT_EQ(c.count(), 4u);
  int logged = 0;
  for (int k = 1; k <= 1100; ++k)
    logged += c.shouldLog(105.0 + 0.01 * k) ? 1 : 0;  // 11 s at 100 Hz
  EXPECT_EQ(logged, 2);  // near 110 s and 115 s (every 100th would be 11 lines)
  EXPECT_EQ(c.count(), 1104u);
}

TEST(RejectCounter, ASecondRejectionLongAfterTheFirstIsLogged) {
  RejectCounter c;
  EXPECT_TRUE(c.shouldLog(0.0));
  EXPECT_TRUE(c.shouldLog(3600.0));  // the old rule waited for the 101st
  EXPECT_EQ(c.count(), 2u);
}

}  // namespace
}  // namespace pecman::onboard::app
