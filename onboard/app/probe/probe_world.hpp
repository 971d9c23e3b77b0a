// ProbeWorld: the bus side of pecman-onboard-probe (the onboard test
// driver): classifies what pecman-onboard sends, integrates a robot pose
// from the motor simulator's wheel feedback, and synthesises LiDAR scans.
// Test tooling (allocates freely); single-threaded; time t [s] passed in.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "onboard/app/config.hpp"
#include "shared/can/decode_any.hpp"
#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/sensor_types.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::onboard::probe {

/// One host (onboard) frame that commands wheel velocities.
struct HostCommand {
  double t = 0.0;
  bool estop_frame = false;  ///< native EStop(assert) from the host / ODrive Estop
  bool velocity = false;     ///< carries wheel velocities (WheelCommand / Set_Input_Vel)
  double left = 0.0;         ///< [rad/s] wheel (ODrive: the latest value of that axis)
  double right = 0.0;
  double own = 0.0;  ///< |velocity| this frame itself carries (native: max of both wheels)
  bool zero() const { return estop_frame || (velocity && own == 0.0); }
  bool forward(double min) const { return velocity && left > min && right > min; }
};

/// ODrive start-up bookkeeping per axis (index 0 left, 1 right).
struct AxisStartup {
  double mode_t = -1.0;        ///< first Set_Controller_Mode(VELOCITY, configured input mode)
  double closed_loop_t = -1.0; ///< first Set_Axis_State(CLOSED_LOOP_CONTROL)
  double first_vel_t = -1.0;   ///< first non-zero Set_Input_Vel
  double running_t = -1.0;     ///< first heartbeat reporting CLOSED_LOOP_CONTROL
  bool wrong_mode = false;     ///< a Set_Controller_Mode with other values
};

class ProbeWorld {
 public:
  explicit ProbeWorld(const app::OnboardConfig& c);

  /// Feeds one received frame; returns the host command it was, if any.
  std::optional<HostCommand> onFrame(double t, const can::CanFrame& f);
  /// Integrates the pose to time t from the last measured wheel speeds.
  void advance(double t);

  const core::Pose2& pose() const { return pose_; }
  double controllerHeartbeatT() const { return ctrl_hb_t_; }
  const std::array<AxisStartup, 2>& startup() const { return startup_; }
  std::uint64_t hostFrames() const { return host_frames_; }

  /// A 360-beam scan (base frame) of `walls` and `discs` seen from pose().
  core::LaserScan scan(const core::WallMap& walls, const std::vector<core::Circle>& discs,
                       double range_max = 10.0) const;

 private:
  void onNative(double t, const can::Decoded& d, std::optional<HostCommand>& out);
  void onODrive(double t, const can::Decoded& d, std::optional<HostCommand>& out);

  app::OnboardConfig c_;
  core::Pose2 pose_;
  double last_t_ = -1.0;
  double meas_l_ = 0.0, meas_r_ = 0.0;  // measured wheel speeds [rad/s]
  double cmd_l_ = 0.0, cmd_r_ = 0.0;    // ODrive: latest commanded per axis
  double ctrl_hb_t_ = -1.0;
  double axis_hb_t_[2] = {-1.0, -1.0};
  std::array<AxisStartup, 2> startup_;
  std::uint64_t host_frames_ = 0;
};

/// A rectangular room [x0, x1] x [y0, y1] as an occupancy grid (walls one
/// cell thick) and as the WallMap used for scan synthesis.
struct Room {
  double x0 = -2.0, y0 = -3.0, x1 = 8.0, y1 = 3.0;
  double resolution = 0.05;
  core::OccupancyGrid grid() const;
  core::WallMap walls() const;
};

}  // namespace pecman::onboard::probe
