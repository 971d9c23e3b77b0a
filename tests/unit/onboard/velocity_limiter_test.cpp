#include "onboard/core/velocity_limiter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pecman::onboard {
namespace {

TEST(VelocityLimiter, RespectsSpeedAccelAndJerkLimits) {
  LimiterParams p;
  ASSERT_TRUE(p.validate().ok());
  VelocityLimiter lim(p);
  const double dt = 0.02;
  double prev_v = 0.0, prev_a = 0.0, peak_a = 0.0;
  for (int i = 0; i < 200; ++i) {
    const core::Twist2 out = lim.step(core::Twist2{5.0, 0.0}, dt);
    const double a = (out.v - prev_v) / dt;
    EXPECT_LE(out.v, p.max_v + 1e-12);
    EXPECT_LE(a, p.max_accel + 1e-9);
    if (i > 0 && out.v < p.max_v) {
      EXPECT_LE(std::abs(a - prev_a) / dt, p.max_jerk + 1e-6) << "step " << i;
    }
    peak_a = std::max(peak_a, a);
    prev_v = out.v;
    prev_a = a;
  }
  EXPECT_DOUBLE_EQ(lim.current().v, p.max_v);
  EXPECT_GT(peak_a, 0.5 * p.max_accel);  // it did accelerate hard, not crawl
}

TEST(VelocityLimiter, ReachesTargetWithoutOvershoot) {
  for (double target : {0.3, -0.15, 0.05}) {
    VelocityLimiter lim{LimiterParams{}};
    double peak = 0.0;
    for (int i = 0; i < 300; ++i) {
      const double v = lim.step(core::Twist2{target, 0.0}, 0.02).v;
      peak = std::max(peak, std::abs(v));
    }
    EXPECT_DOUBLE_EQ(lim.current().v, target);
    EXPECT_LE(peak, std::abs(target) + 1e-12) << target;
  }
}

TEST(VelocityLimiter, DecelerationUsesDecelLimitAndStopNowIsImmediate) {
  LimiterParams p;
  p.max_jerk = 0.0;  // off: pure acceleration limits
  VelocityLimiter lim(p);
  for (int i = 0; i < 100; ++i) lim.step(core::Twist2{0.6, 0.0}, 0.02);
  ASSERT_DOUBLE_EQ(lim.current().v, 0.6);
  const double v1 = lim.step(core::Twist2{0.0, 0.0}, 0.02).v;
  EXPECT_NEAR(0.6 - v1, p.max_decel * 0.02, 1e-12);
  lim.stopNow();
  EXPECT_EQ(lim.current().v, 0.0);
  EXPECT_EQ(lim.step(core::Twist2{0.0, 0.0}, 0.02).v, 0.0);
}

TEST(VelocityLimiter, AngularLimitsAndBadInput) {
  LimiterParams p;
  VelocityLimiter lim(p);
  for (int i = 0; i < 200; ++i) lim.step(core::Twist2{0.0, -10.0}, 0.02);
  EXPECT_DOUBLE_EQ(lim.current().w, -p.max_w);
  lim.step(core::Twist2{NAN, NAN}, 0.02);  // treated as zero targets
  EXPECT_GT(lim.current().w, -p.max_w);
  const core::Twist2 before = lim.current();
  lim.step(core::Twist2{1.0, 1.0}, -1.0);
  EXPECT_EQ(lim.current().w, before.w);
}

TEST(LimiterParams, ValidationNamesTheField) {
  LimiterParams p;
  p.max_decel = -1.0;
  const auto r = p.validate();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("limiter.max_decel"), std::string::npos);
  DiffDriveParams d;
  d.track_width = 0.0;
  ASSERT_FALSE(d.validate().ok());
  EXPECT_NE(d.validate().error().message.find("track_width"), std::string::npos);
}

TEST(DiffDrive, WheelConversionRoundTripsAndKeepsCurvatureWhenSaturated) {
  DiffDriveParams d;
  const core::Twist2 t{0.4, 0.8};
  const WheelSpeeds w = toWheels(t, d);
  EXPECT_NEAR(w.left, (0.4 - 0.8 * 0.15) / 0.05, 1e-12);
  EXPECT_NEAR(w.right, (0.4 + 0.8 * 0.15) / 0.05, 1e-12);
  const core::Twist2 back = fromWheels(w, d);
  EXPECT_NEAR(back.v, t.v, 1e-12);
  EXPECT_NEAR(back.w, t.w, 1e-12);

  const core::Twist2 fast{3.0, 3.0};
  const WheelSpeeds ws = toWheels(fast, d);
  EXPECT_NEAR(std::max(std::abs(ws.left), std::abs(ws.right)), d.max_wheel_speed, 1e-9);
  const core::Twist2 sat = fromWheels(ws, d);
  EXPECT_NEAR(sat.w / sat.v, fast.w / fast.v, 1e-9);
  const WheelSpeeds bad = toWheels(core::Twist2{NAN, 0.0}, d);
  EXPECT_EQ(bad.left, 0.0);
}

}  // namespace
}  // namespace pecman::onboard
