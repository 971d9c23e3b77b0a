// pecman-world with drive: can next to a real pecman-motor-sim process on a
// unix CAN bus: the test plays the onboard host (velocity commands encoded
// with shared/can), the motor simulator answers with encoder frames, and the
// world must move the robot as the differential-drive kinematics say.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "onboard/drivers/can/can_bus.hpp"
#include "shared/can/decode_any.hpp"
#include "shared/can/native_protocol.hpp"
#include "shared/can/odrive_cansimple.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "tests/integration/world/world_test_support.hpp"

namespace pecman::worldtest {
namespace {

using core::Pose2;

constexpr double kWheelR = 0.1, kTrack = 0.5;

std::string config(const std::string& dir, const std::string& bus, const char* profile) {
  writeFile(dir + "/open.walls", "bounds 30 30\n0 0 30 0\n30 0 30 30\n30 30 0 30\n0 30 0 0\n");
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(world: {walls: open.walls}
pedestrians: {count: 5}
robot: {wheel_radius: %g, track_width: %g}
robots:
  - name: robot1
    start: {x: 10, y: 15, yaw: 0}
    transform: {x: 10, y: 15, yaw: 0}
    drive: can
    can: {bus: "%s", profile: %s}
)",
                kWheelR, kTrack, bus.c_str(), profile);
  writeFile(dir + "/world.yaml", buf);
  return dir + "/world.yaml";
}

Pose2 copyPose(const msg::idl::PoseStamped& m) {
  auto p = msg::fromDds(m);
  return p ? p->value : Pose2{NAN, NAN, NAN};
}

// The onboard side: sends wheel-speed commands in the chosen profile.
class Host {
 public:
  Host(can_driver::CanBus& bus, can::Profile profile) : bus_(bus), profile_(profile) {}
  void arm() {
    if (profile_ != can::Profile::kODrive) return;
    for (std::uint8_t n = 0; n < 2; ++n) {
      send(can::odrive::encode(can::odrive::SetControllerMode{n, can::odrive::ControlMode::kVelocity,
                                                              can::odrive::InputMode::kPassthrough}));
      send(can::odrive::encode(can::odrive::SetAxisState{n, can::odrive::AxisState::kClosedLoopControl}));
    }
  }
  void command(double left, double right) {
    if (profile_ == can::Profile::kNative) {
      send(can::native::encode(can::native::WheelCommand{1, left, right, seq_++, 1}));
    } else {  // right motor mirrored (sign -1), gear ratio 1
      send(can::odrive::encode(can::odrive::SetInputVel{0, static_cast<float>(left / (2 * M_PI)), 0.0f}));
      send(can::odrive::encode(can::odrive::SetInputVel{1, static_cast<float>(-right / (2 * M_PI)), 0.0f}));
    }
  }
  /// Commands for `secs` at 50 Hz (the onboard rate).
  void drive(double left, double right, double secs) {
    Ticker tick(20ms);
    for (int k = 0; k < static_cast<int>(secs * 50); ++k) {
      command(left, right);
      tick.wait();
    }
  }
  /// True once a frame of the motor controller arrived (it is up and talking).
  bool waitForController(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      can::CanFrame f;
      while (bus_.receive(f) == can_driver::RecvStatus::kFrame) {
        if (!std::holds_alternative<can::Unknown>(can::decodeAny(f, profile_))) return true;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      pollfd p{bus_.fd(), POLLIN, 0};
      ::poll(&p, 1, static_cast<int>(left.count()));
    }
  }

 private:
  void send(const can::CanFrame& f) { sent_ += bus_.send(f) == can_driver::SendStatus::kOk; }
  can_driver::CanBus& bus_;
  can::Profile profile_;
  std::uint8_t seq_ = 0;
  int sent_ = 0;
};

void motorSimMovesTheWorldRobot(can::Profile profile) {
  const char* pname = can::toString(profile);
  const std::string domain = childDomain();
  auto opts = dds::testing::testParticipantOptions();
  ASSERT_TRUE(opts.ok());
  auto pp = dds::Participant::create(*opts);
  ASSERT_TRUE(pp.ok()) << pp.error().message;
  auto pose = dds::Reader<msg::idl::PoseStamped>::create(*pp, "/robot1/tracked_pose", dds::qos::defaults());
  ASSERT_TRUE(pose.ok());

  ASSERT_FALSE(foreignWriter(*pose)) << "another process publishes /robot1/tracked_pose on test domain " << domain;
  const std::string dir = makeTempDir(pname);
  const std::string bus_spec = "unix:" + dir + "/bus";
  Child motor({PECMAN_MOTOR_SIM_BIN, "--bus", bus_spec, "--profile", pname}, dir + "/motor.log");
  Child world({PECMAN_WORLD_BIN, "--config", config(dir, bus_spec, pname), "--domain", domain, "--record", dir + "/rec"},
              dir + "/world.log");
  ASSERT_TRUE(motor.started() && world.started());
  auto bus = can_driver::openCanBus(bus_spec);
  ASSERT_TRUE(bus.ok()) << bus.error().message;
  Host host(**bus, profile);
  ASSERT_TRUE(host.waitForController(10s)) << motor.log();
  ASSERT_TRUE(pose->waitForWriters(1, 20s).ok()) << world.log();
  const auto p0 = newest(*pose, 10s, copyPose);
  ASSERT_TRUE(p0) << world.log();
  EXPECT_NEAR(p0->x, 0.0, 1e-9);

  // Straight: 5 rad/s on both wheels = 0.5 m/s for 2 s (minus the wheels'
  // 0.08 s spin-up), then zero and a moment to stop.
  host.arm();
  host.drive(5.0, 5.0, 2.0);
  host.drive(0.0, 0.0, 0.5);
  const auto p1 = newest(*pose, 5s, copyPose);
  ASSERT_TRUE(p1);
  EXPECT_NEAR(p1->x, 1.0, 0.12) << world.log() << motor.log();
  EXPECT_NEAR(p1->y, 0.0, 0.02);
  EXPECT_NEAR(p1->yaw, 0.0, 0.02);
  // Turn in place: -2.5 / +2.5 rad/s = +1 rad/s for 1 s.
  host.drive(-2.5, 2.5, 1.0);
  host.drive(0.0, 0.0, 0.5);
  const auto p2 = newest(*pose, 5s, copyPose);
  ASSERT_TRUE(p2);
  EXPECT_NEAR(p2->x, p1->x, 0.02);
  EXPECT_NEAR(p2->y, p1->y, 0.02);
  EXPECT_NEAR(p2->yaw, 1.0, 0.12);

  world.signal(SIGTERM);
  ASSERT_EQ(world.waitExit(5s), 0) << world.log();
  const auto s = nlohmann::json::parse(readFile(dir + "/rec/world-summary.json"));
  const auto& r = s["robots"][0];
  EXPECT_EQ(r["drive"], "can");
  EXPECT_GT(r["encoder_frames"].get<int>(), 200);  // 100 Hz (native) / 2 x 100 Hz (odrive) for > 4 s
  EXPECT_EQ(r["encoder_resets"], 0);
  EXPECT_NEAR(r["distance_m"].get<double>(), p2->x, 0.05);
  motor.signal(SIGTERM);
  EXPECT_EQ(motor.waitExit(5s), 0);
}

TEST(WorldCan, NativeProfileMotorSimMovesTheRobot) { motorSimMovesTheWorldRobot(can::Profile::kNative); }
TEST(WorldCan, OdriveProfileMotorSimMovesTheRobot) { motorSimMovesTheWorldRobot(can::Profile::kODrive); }

}  // namespace
}  // namespace pecman::worldtest
