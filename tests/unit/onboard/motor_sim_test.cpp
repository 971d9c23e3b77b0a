#include "tools/motor-sim/motor_sim.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "onboard/core/motor_link.hpp"

namespace pecman::motorsim {
namespace {

namespace native = can::native;
namespace odrive = can::odrive;

using Frames = std::array<can::CanFrame, MotorSim::kMaxFrames>;

// Steps the sim from t0 to t1 every dt; returns every frame it sent.
std::vector<can::CanFrame> run(MotorSim& sim, double t0, double t1, double dt = 0.005) {
  std::vector<can::CanFrame> all;
  Frames out;
  for (double t = t0; t <= t1 + 1e-12; t += dt) {
    const std::size_t n = sim.step(t, out);
    all.insert(all.end(), out.begin(), out.begin() + static_cast<long>(n));
  }
  return all;
}

std::optional<native::Heartbeat> lastHeartbeat(const std::vector<can::CanFrame>& frames) {
  std::optional<native::Heartbeat> hb;
  for (const auto& f : frames) {
    if (auto h = native::decodeHeartbeat(f)) hb = h;
  }
  return hb;
}

TEST(MotorSim, NativeFollowsCommandsWithFirstOrderDynamics) {
  MotorSimParams p;
  MotorSim sim(p);
  run(sim, 0.0, 0.0);
  double t = 0.0;
  for (; t < 0.5; t += 0.02) {
    sim.onFrame(t, native::encode(native::WheelCommand{1, 10.0, -5.0, 0, 1}));
    run(sim, t + 0.005, t + 0.02);
  }
  EXPECT_EQ(sim.nativeState(), native::NodeState::kRunning);
  // ~0.5 s = 6.25 tau after the first command: error 10 e^-6.25 = 0.019.
  EXPECT_NEAR(sim.left().vel, 10.0, 0.025);
  EXPECT_GT(std::abs(sim.left().vel - 10.0), 0.005);  // and not a jump to the target
  EXPECT_NEAR(sim.right().vel, -5.0, 0.0125);
  // After exactly one time constant from rest a fresh sim is at 1 - 1/e.
  MotorSim fresh(p);
  Frames out;
  fresh.step(0.0, out);
  fresh.onFrame(0.0, native::encode(native::WheelCommand{1, 10.0, 10.0, 0, 1}));
  for (double s = 0.001; s <= p.tau + 1e-9; s += 0.001) fresh.step(s, out);
  EXPECT_NEAR(fresh.left().vel, 10.0 * (1.0 - std::exp(-1.0)), 0.05);
}

TEST(MotorSim, NativeCommandTimeoutStopsWheelsAndIsReported) {
  MotorSimParams p;
  MotorSim sim(p);
  sim.onFrame(0.0, native::encode(native::WheelCommand{1, 8.0, 8.0, 0, 1}));
  run(sim, 0.0, 0.09);
  EXPECT_EQ(sim.nativeState(), native::NodeState::kRunning);
  const auto frames = run(sim, 0.095, 0.8);
  EXPECT_EQ(sim.nativeState(), native::NodeState::kTimeout);
  EXPECT_NEAR(sim.left().vel, 0.0, 0.01);  // decayed for ~0.7 s = 8.7 tau
  int timeouts = 0;
  for (const auto& f : frames) {
    if (auto ft = native::decodeFault(f)) {
      EXPECT_EQ(ft->code, native::FaultCode::kCommandTimeout);
      ++timeouts;
    }
  }
  EXPECT_EQ(timeouts, 1);
  const auto hb = lastHeartbeat(frames);
  ASSERT_TRUE(hb.has_value());
  EXPECT_EQ(hb->state, native::NodeState::kTimeout);
  EXPECT_NE(hb->flags & native::kHeartbeatFlagTimeout, 0);
  // A new command resumes.
  sim.onFrame(0.8, native::encode(native::WheelCommand{1, 1.0, 1.0, 0, 1}));
  run(sim, 0.805, 0.82);
  EXPECT_EQ(sim.nativeState(), native::NodeState::kRunning);
}

TEST(MotorSim, InjectedFaultShowsInHeartbeatAndLatchesUntilCleared) {
  MotorSimParams p;
  p.schedule.push_back({0.2, EventKind::kFault, native::FaultCode::kOvercurrent});
  MotorSim sim(p);
  std::vector<can::CanFrame> frames;
  for (double t = 0.0; t < 0.5; t += 0.02) {
    sim.onFrame(t, native::encode(native::WheelCommand{1, 5.0, 5.0, 0, 1}));
    auto f = run(sim, t, t + 0.015);
    frames.insert(frames.end(), f.begin(), f.end());
  }
  EXPECT_EQ(sim.nativeState(), native::NodeState::kFault);
  const auto hb = lastHeartbeat(frames);
  ASSERT_TRUE(hb.has_value());
  EXPECT_EQ(hb->state, native::NodeState::kFault);
  EXPECT_EQ(hb->fault, native::FaultCode::kOvercurrent);
  EXPECT_LT(std::abs(sim.left().vel), 0.5);  // commands ignored, wheels coasted down
  bool fault_frame = false;
  for (const auto& f : frames) fault_frame |= native::decodeFault(f).has_value();
  EXPECT_TRUE(fault_frame);
  sim.onFrame(0.5, native::encode(native::DriveControl{1, native::DriveCommand::kClearFaults}));
  EXPECT_EQ(sim.nativeState(), native::NodeState::kIdle);
  EXPECT_FALSE(sim.drainEvents().empty());
}

TEST(MotorSim, NativeEStopLatchesUntilRelease) {
  MotorSim sim{MotorSimParams{}};
  sim.onFrame(0.0, native::encode(native::WheelCommand{1, 5.0, 5.0, 0, 1}));
  sim.onFrame(0.01, native::encode(native::EStop{true, 0, 2}));
  sim.onFrame(0.02, native::encode(native::WheelCommand{1, 5.0, 5.0, 1, 1}));
  EXPECT_EQ(sim.nativeState(), native::NodeState::kEStop);
  sim.onFrame(0.03, native::encode(native::EStop{false, 0, 0}));
  EXPECT_EQ(sim.nativeState(), native::NodeState::kIdle);
}

TEST(MotorSim, SilentControllerSendsNothingAndItsTimeoutStillStops) {
  MotorSimParams p;
  p.schedule.push_back({0.1, EventKind::kSilent, {}});
  MotorSim sim(p);
  sim.onFrame(0.0, native::encode(native::WheelCommand{1, 5.0, 5.0, 0, 1}));
  run(sim, 0.0, 0.09);
  sim.onFrame(0.09, native::encode(native::WheelCommand{1, 5.0, 5.0, 0, 1}));
  const auto frames = run(sim, 0.1, 1.0);
  EXPECT_TRUE(frames.empty());
  EXPECT_NEAR(sim.left().vel, 0.0, 0.01);
}

TEST(MotorSim, ODriveWatchdogEstopAndClear) {
  MotorSimParams p;
  p.profile = can::Profile::kODrive;
  MotorSim sim(p);
  sim.onFrame(0.0, odrive::encode(odrive::SetInputVel{0, 1.0f, 0.0f}));
  run(sim, 0.0, 0.05);
  EXPECT_EQ(sim.left().vel, 0.0);  // not in closed loop yet
  sim.onFrame(0.05, odrive::encode(odrive::SetAxisState{0, odrive::AxisState::kClosedLoopControl}));
  sim.onFrame(0.05, odrive::encode(odrive::SetInputVel{0, 1.0f, 0.0f}));
  run(sim, 0.055, 0.1);
  EXPECT_GT(sim.left().vel, 1.0);
  const auto frames = run(sim, 0.105, 0.4);  // no more commands: watchdog
  EXPECT_NE(sim.axisError(0) & odrive::kErrorWatchdogExpired, 0u);
  EXPECT_EQ(sim.axisState(0), odrive::AxisState::kIdle);
  bool hb_err = false;
  for (const auto& f : frames) {
    if (auto hb = odrive::decodeHeartbeat(f); hb && hb->node == 0) {
      hb_err |= (hb->axis_error & odrive::kErrorWatchdogExpired) != 0;
    }
  }
  EXPECT_TRUE(hb_err);
  sim.onFrame(0.4, odrive::encode(odrive::ClearErrors{0}));
  EXPECT_EQ(sim.axisError(0), 0u);
  sim.onFrame(0.41, odrive::encode(odrive::Estop{1}));
  EXPECT_NE(sim.axisError(1) & odrive::kErrorEstopRequested, 0u);
}

// MotorLink (host side) and MotorSim (controller side) wired back to back.
void closedLoop(can::Profile profile) {
  onboard::MotorLinkParams lp;
  lp.profile = profile;
  MotorSimParams sp;
  sp.profile = profile;
  onboard::MotorLink link(lp);
  MotorSim sim(sp);
  std::array<can::CanFrame, onboard::MotorLink::kMaxFrames> tx;
  Frames rx;
  const onboard::WheelSpeeds want{6.0, 4.0};
  for (int i = 0; i < 100; ++i) {  // 2 s at 50 Hz, sim at 200 Hz
    const double t = 0.02 * i;
    const std::size_t n = link.commandFrames(t, want, false, 0, tx);
    for (std::size_t j = 0; j < n; ++j) sim.onFrame(t, tx[j]);
    for (int k = 0; k < 4; ++k) {
      const double ts = t + 0.005 * k;
      const std::size_t m = sim.step(ts, rx);
      for (std::size_t j = 0; j < m; ++j) link.onFrame(ts, rx[j]);
    }
  }
  EXPECT_TRUE(link.feedback().running);
  EXPECT_FALSE(link.feedback().fault);
  EXPECT_GT(link.feedback().heartbeat_t, 1.8);
  EXPECT_NEAR(link.feedback().measured.left, 6.0, 0.05);
  EXPECT_NEAR(link.feedback().measured.right, 4.0, 0.05);
  EXPECT_NEAR(link.feedback().left_pos, sim.left().pos, 0.05);
}

TEST(MotorSim, ClosedLoopWithMotorLinkNative) { closedLoop(can::Profile::kNative); }
TEST(MotorSim, ClosedLoopWithMotorLinkODrive) { closedLoop(can::Profile::kODrive); }

TEST(MotorSim, ScheduleParsing) {
  const auto ok = parseSchedule("# test\n1.5 fault overcurrent\n2 clear  # comment\n3 silent\n4 resume\n",
                                "sched.txt");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  ASSERT_EQ(ok->size(), 4u);
  EXPECT_EQ((*ok)[0].fault, native::FaultCode::kOvercurrent);
  EXPECT_EQ((*ok)[3].kind, EventKind::kResume);
  const auto bad = parseSchedule("1 fault melted\n", "sched.txt");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("sched.txt:1"), std::string::npos);
  EXPECT_FALSE(parseSchedule("x silent\n", "s").ok());
  EXPECT_FALSE(parseSchedule("1 explode\n", "s").ok());
}

}  // namespace
}  // namespace pecman::motorsim
