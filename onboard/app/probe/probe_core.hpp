// Probe: the loop and I/O of pecman-onboard-probe (internal to probe.cpp).
// Two threads: a receive thread blocks in poll() on the bus fd, stamps
// every frame on arrival (CLOCK_MONOTONIC, so measured latencies do not
// include the publishing tick) and queues it; the scenario thread wakes on
// queued frames or its 10 ms publishing tick, processes frames, publishes
// and reads DDS. (A single thread lost frames on the unix bus, whose
// per-socket queue holds only net.unix.max_dgram_qlen datagrams, while a
// reliable DDS write blocked.)
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "onboard/app/probe/probe.hpp"
#include "onboard/app/probe/probe_world.hpp"
#include "onboard/drivers/can/can_bus.hpp"
#include "shared/msg/dds/endpoint.hpp"

namespace pecman::onboard::probe {

struct EstopObs {
  bool valid = false;
  bool active = false;
  std::uint32_t reasons = 0;
  std::string text;
  double t = -1.0;
};

class Probe {
 public:
  Probe(const ProbeOptions& o, ProbeReport& r);
  ~Probe();
  core::Result<void> init();

  double now() const;
  /// Runs the loop until pred() holds (true) or timeout_s passed (false).
  bool runUntil(const std::function<bool()>& pred, double timeout_s);
  void runFor(double s) { (void)runUntil([] { return false; }, s); }
  /// Armed (estop_state inactive) and forward commands for at least `hold`.
  bool moving(double hold = 0.5) const;

  void publishEstop(bool active);
  /// /<robot>/coord for this robot (target in the map frame).
  void publishCoord(core::CoordMode mode, const core::Vec2& target = core::Vec2(0, 0), double max_speed = 0.0);
  void publishMap();
  void setStraightPlan(double length);
  void setArcPlan(double radius, double angle);

  /// Index of the first zero-velocity host frame at index >= mark
  /// (commands.size() if none yet).
  std::size_t firstZeroSince(std::size_t mark) const;
  /// Velocity frames with a non-zero value at index >= from.
  std::size_t nonZeroSince(std::size_t from) const;
  std::size_t mark() const { return commands.size(); }

  void fail(const std::string& what);
  void note(const std::string& what);
  void metric(const std::string& name, double v);

  const ProbeOptions& opt;
  const app::OnboardConfig& cfg;
  ProbeReport& report;
  ProbeWorld world;
  // What the probe publishes (scenarios switch these).
  bool send_pose = true, send_hb = true, send_plan = true, send_scan = false;
  std::vector<core::Vec2> plan;
  Room room;
  core::WallMap room_walls;
  std::vector<core::Circle> discs;
  // What it saw.
  EstopObs estop;
  std::vector<HostCommand> commands;
  double forward_since = -1.0;
  double last_hb_sent = -1.0, last_plan_sent = -1.0, last_pose_sent = -1.0;
  std::vector<core::TrackedObstacle> obstacles;
  double obstacles_t = -1.0;
  std::uint64_t robot_heartbeats = 0;

 private:
  void rxLoop();
  void onFrames();
  void periodic(double t);
  void readDds(double t);

  std::unique_ptr<can_driver::CanBus> bus_;
  std::optional<dds::Participant> pp_;
  std::optional<dds::Writer<msg::idl::Path>> w_plan_;
  std::optional<dds::Writer<msg::idl::PoseStamped>> w_pose_;
  std::optional<dds::Writer<msg::idl::Heartbeat>> w_hb_;
  std::optional<dds::Writer<msg::idl::Bool>> w_estop_;
  std::optional<dds::Writer<msg::idl::CoordCommand>> w_coord_;
  std::optional<dds::Writer<msg::idl::LaserScan>> w_scan_;
  std::optional<dds::Writer<msg::idl::OccupancyGrid>> w_map_;
  std::optional<dds::Reader<msg::idl::EstopState>> r_estop_;
  std::optional<dds::Reader<msg::idl::ObstacleArray>> r_obstacles_;
  std::optional<dds::Reader<msg::idl::Heartbeat>> r_hb_;
  double next_pose_ = 0.0, next_hb_ = 0.0, next_plan_ = 0.0, next_scan_ = 0.0;
  std::uint64_t hb_seq_ = 0;
  std::FILE* log_ = nullptr;
  struct Rx {
    double t;
    can::CanFrame f;
  };
  std::thread rx_thread_;
  std::atomic<bool> rx_stop_{false};
  std::mutex rx_mutex_;
  std::condition_variable rx_cv_;
  std::vector<Rx> rx_queue_;
};

}  // namespace pecman::onboard::probe
