// Internal to pecman::world_node: the WorldNode process pieces shared by
// world_node.cpp (set-up, threads) and world_loop.cpp (the fixed-rate loop,
// sensors, summary). See world_node.hpp for the thread design.
#pragma once

#include <sys/resource.h>

#include <ctime>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "onboard/drivers/can/can_bus.hpp"
#include "shared/msg/dds/waitset.hpp"
#include "tools/world/diff_drive.hpp"
#include "tools/world/lidar.hpp"
#include "tools/world/publisher.hpp"
#include "tools/world/recorder.hpp"
#include "tools/world/world_node.hpp"
#include "tools/world/world_sim.hpp"

namespace pecman::world::detail {

inline double monoNow() {
  timespec ts;
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

inline std::int64_t realNowNs() {
  timespec ts;
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

inline double cpuSeconds() {
  rusage ru{};
  ::getrusage(RUSAGE_SELF, &ru);
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(ru.ru_utime) + s(ru.ru_stime);
}

/// Newest cmd_vel per robot, written by the DDS thread, read by the loop.
class CmdInbox {
 public:
  explicit CmdInbox(std::size_t n) : twist_(n), rx_t_(n, -1e300), received_(n, 0), rejected_(n, 0) {}
  void set(std::size_t i, const core::Twist2& t, double rx) {
    std::lock_guard lk(m_);
    twist_[i] = t;
    rx_t_[i] = rx;
    ++received_[i];
  }
  void reject(std::size_t i) {
    std::lock_guard lk(m_);
    ++rejected_[i];
  }
  /// The twist in force at `now` (zero once older than timeout).
  core::Twist2 get(std::size_t i, double now, double timeout) {
    std::lock_guard lk(m_);
    return now - rx_t_[i] <= timeout ? twist_[i] : core::Twist2{};
  }
  std::uint64_t received(std::size_t i) {
    std::lock_guard lk(m_);
    return received_[i];
  }
  std::uint64_t rejected(std::size_t i) {
    std::lock_guard lk(m_);
    return rejected_[i];
  }

 private:
  std::mutex m_;
  std::vector<core::Twist2> twist_;
  std::vector<double> rx_t_;
  std::vector<std::uint64_t> received_, rejected_;
};

struct RobotRt {
  RobotRt(const RobotParams& rp, const core::Box& world_box, const WorldConfig& c, core::Rng noise_rng)
      : p(rp),
        topics(RobotTopics::forRobot(rp.name)),
        t_inv(rp.transform.inverse()),
        grid(OccupancyBuilder::frameBounds(world_box, rp.transform, c.map.margin), c.map.resolution),
        noise(noise_rng) {}
  const RobotParams& p;
  RobotTopics topics;
  core::Pose2 t_inv;  // "map" -> "<robot>/map"
  std::unique_ptr<can_driver::CanBus> bus;
  std::unique_ptr<WheelOdometry> odo;
  OccupancyBuilder grid;
  ScanBuffer scan;
  core::LaserScan staging_scan;
  core::OccupancyGrid staging_grid;
  core::Rng noise;
  std::vector<core::Circle> bodies;
  double next_scan = 0.0, next_map = 0.0;
  std::uint64_t scans = 0, maps = 0, bus_errors = 0;
};

// Advances `next` past `t` by whole periods (no burst after a stall).
inline bool due(double t, double& next, double period) {
  if (t + 1e-9 < next) return false;
  next += period;
  if (next <= t) next = t + period;
  return true;
}

class Node {
 public:
  Node(const WorldConfig& c, BuiltWorld w, const RunOptions& o)
      : c_(c), o_(o), name_(w.name),
        world_(std::move(w.walls), c.robots, w.starts, w.goals, c.pedestrians, c.world.goal_tolerance,
               std::move(w.walkable)),
        inbox_(c.robots.size()), outbox_(c.robots.size()) {
    core::Rng seeds(c.lidar.seed);
    const double scan_period = 1.0 / c.lidar.rate;
    for (std::size_t i = 0; i < c.robots.size(); ++i) {
      robots_.push_back(std::make_unique<RobotRt>(c.robots[i], world_.walls().bounds(), c, seeds.split(i + 1)));
      robots_.back()->next_scan = scan_period * static_cast<double>(i) / static_cast<double>(c.robots.size());
    }
  }
  ~Node() { stopThreads(); }

  core::Result<void> start();
  int run();

 private:
  core::Result<void> openBuses();
  core::Result<void> startDds();
  core::Result<void> setupFds();
  void stopThreads();
  void physicsStep(double now);
  void sensors(std::int64_t stamp);
  void scanRobot(std::size_t i, std::int64_t stamp);
  void reportContacts();
  nlohmann::json summary(double wall_s, double cpu_s, const char* why);

  const WorldConfig& c_;
  RunOptions o_;
  std::string name_;
  WorldSim world_;
  std::vector<std::unique_ptr<RobotRt>> robots_;
  CmdInbox inbox_;
  Outbox outbox_;
  std::optional<dds::Participant> pp_;
  std::vector<dds::Reader<msg::idl::Twist>> cmd_readers_;
  std::vector<std::size_t> cmd_robot_;  // robot index of each reader
  std::optional<dds::WaitSet> ws_;
  std::unique_ptr<Publisher> publisher_;
  std::thread rx_thread_, pub_thread_;
  std::unique_ptr<Recorder> recorder_;
  int ep_ = -1, tfd_ = -1, sfd_ = -1;
  double next_pose_ = 0.0, next_record_ = 0.0;
  std::uint64_t skipped_steps_ = 0, late_wakes_ = 0;
  std::int64_t start_realtime_ns_ = 0;  // CLOCK_REALTIME at sim time 0 (summary: start_realtime_s)
  std::vector<Contact> contacts_;
};

}  // namespace pecman::world::detail
