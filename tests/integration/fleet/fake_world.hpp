// FakeWorld: a tiny stand-in for pecman-world in the fleet tests. For each
// robot it publishes /<r>/tracked_pose (20 Hz) and /<r>/map (an occupancy
// grid of the true walls within sensor_range of everywhere the robot has
// been, no occlusion), both in the robot's SLAM frame "<r>/map" (world pose
// composed with T_i^-1, as the system contract says), and moves the robot
// along its latest /<r>/plan like a perfect follower at `speed`. It records
// whether any robot's centre crossed a true wall.
// Thread: one, started by start(), stopped by stop() or the destructor.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "shared/core/pose.hpp"
#include "shared/core/wall_map.hpp"
#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/types.hpp"

namespace pecman::fleet_testing {

struct FakeRobot {
  std::string name;
  core::Pose2 transform;   ///< T_i: "<name>/map" in the world/planning frame
  core::Vec2 start;        ///< world frame
};

struct FakeWorldOptions {
  double speed = 1.0;           ///< [m/s]
  double rate_hz = 20.0;
  double map_period_s = 0.5;    ///< map republish period (when it changed)
  double sensor_range = 6.0;    ///< [m]
  double resolution = 0.1;      ///< [m/cell]
  bool publish_maps = true;
};

class FakeWorld {
 public:
  static core::Result<std::unique_ptr<FakeWorld>> create(const dds::Participant& pp, core::WallMap truth,
                                                         std::vector<FakeRobot> robots, FakeWorldOptions options);
  ~FakeWorld();

  void start();
  void stop();

  core::Vec2 position(std::size_t i) const;
  std::uint64_t plansReceived(std::size_t i) const;
  /// Latest plan of robot i (world frame), empty if none.
  std::vector<core::Vec2> plan(std::size_t i) const;
  int wallCrossings() const { return crossings_.load(); }
  /// Stop publishing robot i's pose (it goes silent: "lost") or resume.
  void setSilent(std::size_t i, bool silent);

 private:
  struct Robot;
  FakeWorld(core::WallMap truth, FakeWorldOptions options);
  void run();
  void step(Robot& r, double dt, double t, std::int64_t stamp_ns);
  void publishMap(Robot& r, std::int64_t stamp_ns);

  core::WallMap truth_;
  FakeWorldOptions opt_;
  std::vector<std::unique_ptr<Robot>> robots_;
  mutable std::mutex mu_;
  std::atomic<bool> stop_{false};
  std::atomic<int> crossings_{0};
  std::thread thread_;
};

/// Moves `pos` `distance` metres along `path` from the point of the path
/// closest to `pos` (a perfect follower); the end if shorter.
core::Vec2 followPath(const std::vector<core::Vec2>& path, const core::Vec2& pos, double distance);

}  // namespace pecman::fleet_testing
