#include "onboard/core/estop_supervisor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>

namespace pecman::onboard {
namespace {

// All sources healthy at time t.
SupervisorInputs healthy(double t) {
  SupervisorInputs in;
  in.plan_t = in.central_t = in.pose_t = in.motor_t = t;
  return in;
}

EStopSupervisor armed(const SupervisorParams& p = {}) {
  EStopSupervisor s(p);
  EXPECT_FALSE(s.step(0.0, healthy(0.0)).active);
  return s;
}

// An armed supervisor stepped with every source fresh but one, whose last
// message came at `source_t`.
struct OneLateSource {
  explicit OneLateSource(double SupervisorInputs::*source) : s(armed()), stamp(source) {}
  EStopState at(double t, double source_t) {
    SupervisorInputs in = healthy(t);
    in.*stamp = source_t;
    return s.step(t, in);
  }
  EStopSupervisor s;
  double SupervisorInputs::*stamp;
};

TEST(EStopSupervisor, WaitsForInputsWithoutLatching) {
  EStopSupervisor s{SupervisorParams{}};
  SupervisorInputs in;  // nothing received yet
  const EStopState& st = s.step(0.0, in);
  EXPECT_TRUE(st.active);
  EXPECT_FALSE(st.latched);
  EXPECT_NE(st.reasons & kReasonCentralLost, 0u);
  EXPECT_NE(std::string(st.text.data()).find("waiting"), std::string::npos);
  EXPECT_FALSE(s.step(0.1, healthy(0.1)).active);  // arms by itself, no reset needed
}

struct SourceCase {
  const char* name;
  std::uint32_t reason;
  std::function<void(SupervisorInputs&, double t)> fault;  // make this one source bad at t
};

TEST(EStopSupervisor, EverySourceLatchesUntilReset) {
  const SupervisorParams p;
  const SourceCase cases[] = {
      {"central", kReasonCentralLost,
       [&](auto& in, double t) { in.central_t = t - p.central_grace - 0.001; }},
      {"pose", kReasonPoseStale, [&](auto& in, double t) { in.pose_t = t - p.pose_grace - 0.01; }},
      {"motor heartbeat", kReasonMotorLost,
       [&](auto& in, double t) { in.motor_t = t - p.motor_grace - 0.01; }},
      {"motor fault", kReasonMotorFault, [](auto& in, double) { in.motor_fault = true; }},
      {"bus down", kReasonBusDown, [](auto& in, double) { in.bus_down = true; }},
      {"bus off", kReasonBusOff, [](auto& in, double) { in.bus_off = true; }},
      {"external", kReasonExternal, [](auto& in, double) { in.external = true; }},
  };
  std::uint32_t all = 0;
  for (const SourceCase& c : cases) {
    SCOPED_TRACE(c.name);
    EStopSupervisor s = armed(p);
    SupervisorInputs bad = healthy(1.0);
    c.fault(bad, 1.0);
    const EStopState& st = s.step(1.0, bad);
    EXPECT_TRUE(st.active);
    EXPECT_TRUE(st.latched);
    EXPECT_EQ(st.first_reason, c.reason);
    EXPECT_EQ(st.reasons, c.reason);
    EXPECT_DOUBLE_EQ(st.since, 1.0);
    EXPECT_NE(std::string(st.text.data()).find(reasonName(c.reason)), std::string::npos)
        << st.text.data();
    // Source recovers: still latched.
    EXPECT_TRUE(s.step(1.02, healthy(1.02)).active);
    // Reset while the source is bad is refused and names it.
    EXPECT_EQ(s.reset(1.03, bad) & c.reason, c.reason);
    EXPECT_TRUE(s.state().active);
    // Reset when healthy clears.
    EXPECT_EQ(s.reset(1.04, healthy(1.04)), 0u);
    EXPECT_FALSE(s.state().active);
    EXPECT_FALSE(s.step(1.06, healthy(1.06)).active);
    all |= c.reason;
  }
  EXPECT_EQ(all, static_cast<std::uint32_t>(kReasonAll) & ~(kZoneReasons | kReasonPlanStale));
}

// A stale plan while following stops the robot and never latches (issue 21
// item 6: a restarted central plans its first trees more than plan_timeout
// after its first heartbeat; before, every robot latched "plan stale" and
// waited for a person). The next plan ends the stop; it never blocks a reset.
TEST(EStopSupervisor, StalePlanStopsAndResumesWithoutLatching) {
  const SupervisorParams p;
  EStopSupervisor s = armed(p);
  SupervisorInputs in = healthy(10.0);
  in.plan_t = 10.0 - p.plan_timeout - 0.01;
  EXPECT_EQ(s.evaluate(10.0, in), 0u);
  const EStopState& st = s.step(10.0, in);
  EXPECT_FALSE(st.active);
  EXPECT_FALSE(st.latched);
  EXPECT_EQ(st.stopping, static_cast<std::uint32_t>(kReasonPlanStale));
  EXPECT_NE(std::string(st.text.data()).find("no fresh plan (1.010 s > 1.000 s)"), std::string::npos) << st.text.data();
  in = healthy(60.0);  // still no plan a minute later: still only a stop
  in.plan_t = 10.0 - p.plan_timeout - 0.01;
  EXPECT_FALSE(s.step(60.0, in).latched);
  EXPECT_EQ(s.reset(60.0, in), 0u);
  const EStopState& back = s.step(60.02, healthy(60.02));  // a plan arrives
  EXPECT_FALSE(back.active);
  EXPECT_EQ(back.stopping, 0u);
  EXPECT_STREQ(back.text.data(), "ok");
}

// A graded source (`stamp`): older than `timeout` a stop that names it
// (`stop_text`) and ends when the source is back, older than `grace` the
// latch (`latch_text`).
void expectGraded(double SupervisorInputs::*stamp, std::uint32_t reason, double timeout, double grace,
                  const char* stop_text, const char* latch_text) {
  OneLateSource src(stamp);
  const auto at = [&](double t, double source_t) { return src.at(t, source_t); };
  EXPECT_EQ(at(1.0 + timeout - 0.01, 1.0).stopping, 0u);
  EStopState st = at(1.0 + timeout + 0.01, 1.0);
  EXPECT_FALSE(st.active);
  EXPECT_EQ(st.stopping, reason);
  EXPECT_NE(std::string(st.text.data()).find(stop_text), std::string::npos) << st.text.data();
  EXPECT_FALSE(at(1.0 + grace - 0.01, 1.0).latched);
  const double back = 1.0 + grace;
  st = at(back, back);  // the source is back
  EXPECT_FALSE(st.active);
  EXPECT_EQ(st.stopping, 0u);
  st = at(back + grace + 0.01, back);
  EXPECT_TRUE(st.latched);
  EXPECT_EQ(st.first_reason, reason);
  EXPECT_NE(std::string(st.text.data()).find(latch_text), std::string::npos) << st.text.data();
}

// The motor-controller heartbeat is graded like central's: older than
// motor_timeout a stop that ends when heartbeats return (a controller
// process delayed by a loaded host), older than motor_grace the latch.
TEST(EStopSupervisor, MotorHeartbeatIsGraded) {
  const SupervisorParams p;
  ASSERT_DOUBLE_EQ(p.motor_timeout, 0.35);
  ASSERT_DOUBLE_EQ(p.motor_grace, 1.0);
  expectGraded(&SupervisorInputs::motor_t, kReasonMotorLost, p.motor_timeout, p.motor_grace,
               "motor controller heartbeat late", "(1.010 s > 1.000 s)");
}

// The pose is graded too: the 60-minute soaks on a loaded host latched
// "pose stale" in 3 incidents (0.5-1.0 s gaps in /tracked_pose with world
// and central alive), each needing a reset. It halts at once (no ramp).
TEST(EStopSupervisor, PoseGapIsGraded) {
  const SupervisorParams p;
  ASSERT_DOUBLE_EQ(p.pose_grace, 2.0);
  EXPECT_NE(kHaltReasons & kReasonPoseStale, 0u) << "zero at once, not a ramp";
  expectGraded(&SupervisorInputs::pose_t, kReasonPoseStale, p.pose_timeout, p.pose_grace, "resumes by itself",
               "(2.010 s > 2.000 s)");
}

// Stop zone (issue 21 item 3): occupancy stops without latching and the
// stop ends by itself when the zone clears; it never blocks a reset.
// (Before: the zone reasons latched like every other source.)
TEST(EStopSupervisor, ZoneReasonsStopWithoutLatching) {
  for (const std::uint32_t reason : {kReasonObstacleInZone, kReasonScanInZone}) {
    SCOPED_TRACE(reasonName(reason));
    EStopSupervisor s = armed();
    SupervisorInputs in = healthy(1.0);
    in.obstacle_in_zone = reason == kReasonObstacleInZone;
    in.scan_in_zone = reason == kReasonScanInZone;
    EXPECT_EQ(s.evaluate(1.0, in), 0u);
    EXPECT_EQ(s.evaluateStops(1.0, in), reason);
    const EStopState& st = s.step(1.0, in);
    EXPECT_FALSE(st.active);
    EXPECT_FALSE(st.latched);
    EXPECT_EQ(st.stopping, reason);
    EXPECT_NE(std::string(st.text.data()).find(reasonName(reason)), std::string::npos) << st.text.data();
    EXPECT_EQ(s.reset(1.01, in), 0u);  // nothing latched
    const EStopState& clear = s.step(1.02, healthy(1.02));
    EXPECT_FALSE(clear.active);
    EXPECT_EQ(clear.stopping, 0u);
    EXPECT_STREQ(clear.text.data(), "ok");
  }
}

// Graded link loss (issue 21 item 4), defaults: age < 0.10 s fine; a
// controlled, non-latching stop whose scale falls to 0 at 0.15 s; latched
// only beyond central_grace (1 s); a fresh heartbeat ends the stop.
TEST(EStopSupervisor, CentralHeartbeatIsGraded) {
  const SupervisorParams p;
  ASSERT_DOUBLE_EQ(p.central_timeout, 0.15);
  ASSERT_DOUBLE_EQ(p.central_stop_ramp, 0.05);
  ASSERT_DOUBLE_EQ(p.central_grace, 1.0);
  OneLateSource src(&SupervisorInputs::central_t);
  const auto at = [&](double t) { return src.at(t, 0.0); };
  EStopState st = at(0.099);
  EXPECT_FALSE(st.active);
  EXPECT_EQ(st.stopping, 0u);
  EXPECT_DOUBLE_EQ(st.link_scale, 1.0);
  st = at(0.125);
  EXPECT_FALSE(st.active);
  EXPECT_EQ(st.stopping, static_cast<std::uint32_t>(kReasonCentralLost));
  EXPECT_NEAR(st.link_scale, 0.5, 1e-9);
  EXPECT_NE(std::string(st.text.data()).find("resumes by itself"), std::string::npos) << st.text.data();
  st = at(0.15);
  EXPECT_DOUBLE_EQ(st.link_scale, 0.0);  // zero at central_timeout
  st = at(0.999);
  EXPECT_FALSE(st.active);
  EXPECT_FALSE(st.latched);
  EXPECT_DOUBLE_EQ(st.link_scale, 0.0);
  st = at(1.001);
  EXPECT_TRUE(st.latched);
  EXPECT_EQ(st.first_reason, kReasonCentralLost);
  EXPECT_NE(std::string(st.text.data()).find("1.001 s > 1.000 s"), std::string::npos) << st.text.data();
}

TEST(EStopSupervisor, ShortCentralGapResumesByItself) {
  EStopSupervisor s = armed();
  SupervisorInputs in = healthy(0.5);
  in.central_t = 0.0;
  EXPECT_EQ(s.step(0.5, in).stopping, static_cast<std::uint32_t>(kReasonCentralLost));
  in = healthy(0.52);  // the heartbeat is back
  const EStopState& st = s.step(0.52, in);
  EXPECT_FALSE(st.active);
  EXPECT_EQ(st.stopping, 0u);
  EXPECT_DOUBLE_EQ(st.link_scale, 1.0);
  EXPECT_STREQ(st.text.data(), "ok");
}

TEST(EStopSupervisor, ZeroRampStopsAtTheTimeout) {
  SupervisorParams p;
  p.central_stop_ramp = 0.0;
  EStopSupervisor s = armed(p);
  SupervisorInputs in = healthy(0.15);
  in.central_t = 0.0;
  EXPECT_EQ(s.step(0.15, in).stopping, 0u);
  EXPECT_DOUBLE_EQ(s.state().link_scale, 1.0);
  in.plan_t = in.pose_t = in.motor_t = 0.151;
  EXPECT_EQ(s.step(0.151, in).stopping, static_cast<std::uint32_t>(kReasonCentralLost));
  EXPECT_DOUBLE_EQ(s.state().link_scale, 0.0);
}

TEST(EStopSupervisor, AccumulatesReasonsAndKeepsTheFirst) {
  EStopSupervisor s = armed();
  SupervisorInputs in = healthy(1.0);
  in.external = true;
  s.step(1.0, in);
  in = healthy(1.1);
  in.bus_off = true;
  const EStopState& st = s.step(1.1, in);
  EXPECT_EQ(st.first_reason, kReasonExternal);
  EXPECT_EQ(st.reasons, kReasonExternal | kReasonBusOff);
  EXPECT_EQ(st.current, kReasonBusOff);
}

TEST(EStopSupervisor, PlanNotRequiredWhileHoldingAndDisabledSources) {
  SupervisorParams p;
  p.enabled = kReasonAll & ~kReasonCentralLost;
  EStopSupervisor s = armed(p);
  SupervisorInputs in = healthy(5.0);
  in.plan_t = kNever;
  in.plan_required = false;
  in.central_t = kNever;  // disabled source
  EXPECT_FALSE(s.step(5.0, in).active);
  in.plan_required = true;
  EXPECT_FALSE(s.step(5.02, in).active);
  EXPECT_EQ(s.state().stopping, static_cast<std::uint32_t>(kReasonPlanStale));
}

TEST(EStopSupervisor, FutureTimestampsCountAsStale) {
  EStopSupervisor s = armed();
  SupervisorInputs in = healthy(1.0);
  in.pose_t = 5.0;  // a clock jump
  EXPECT_TRUE(s.step(1.0, in).active);
  EXPECT_EQ(s.state().first_reason, kReasonPoseStale);
}

TEST(SupervisorParams, Validation) {
  SupervisorParams p;
  EXPECT_TRUE(p.validate().ok());
  p.central_timeout = 0.0;
  ASSERT_FALSE(p.validate().ok());
  EXPECT_NE(p.validate().error().message.find("central_timeout"), std::string::npos);
  p = SupervisorParams{};
  p.enabled = 1u << 20;
  EXPECT_FALSE(p.validate().ok());
  for (double ramp : {-0.01, 0.15, 0.2, std::nan("")}) {
    p = SupervisorParams{};
    p.central_stop_ramp = ramp;
    ASSERT_FALSE(p.validate().ok()) << ramp;
    EXPECT_NE(p.validate().error().message.find("central_stop_ramp"), std::string::npos);
  }
  p = SupervisorParams{};
  p.central_grace = 0.1;  // below central_timeout
  ASSERT_FALSE(p.validate().ok());
  EXPECT_NE(p.validate().error().message.find("central_grace"), std::string::npos);
  p = SupervisorParams{};
  p.motor_grace = 0.3;  // below motor_timeout
  ASSERT_FALSE(p.validate().ok());
  EXPECT_NE(p.validate().error().message.find("motor_grace = 0.300000: expected >= supervisor.motor_timeout"),
            std::string::npos) << p.validate().error().message;
}

}  // namespace
}  // namespace pecman::onboard
