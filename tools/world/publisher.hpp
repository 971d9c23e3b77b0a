// Outbox + Publisher: hands the physics thread's outputs to the DDS writers
// without ever blocking the physics loop on DDS.
//
// Design: per robot three latest-wins slots (pose, scan, map). The physics
// thread fills its own staging buffer and swaps it into the slot under one
// short mutex (no copy and, after the first rounds, no allocation: buffers
// rotate between staging, slot and the publisher's local copy). The
// publisher thread blocks on a condition variable (no polling) until a slot
// is pending or stop() is called, swaps the pending buffers out, and writes
// them: a reliable writer that blocks on a slow reader delays only newer
// samples of that slot, which then replace the stale one (latest wins), and
// never the physics. Writes use the presets of docs/DDS.md; the map writer's
// max_blocking_time is lowered to 0.25 s (writer-local; it does not affect
// matching) so a stuck reader cannot delay shutdown by the preset's 2 s.
// Thread safety: post*() from one producer thread; run() on one publisher
// thread; stop() from anywhere.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"
#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/types.hpp"

namespace pecman::world {

/// What a robot's topics are called and which frames they carry.
struct RobotTopics {
  std::string pose, scan, map, cmd_vel;  ///< "/robot1/tracked_pose", ...
  std::string map_frame, base_frame;     ///< "robot1/map", "robot1/base_link"
  static RobotTopics forRobot(const std::string& name);
};

/// Per-topic counters (read after the publisher thread has stopped).
struct TopicCounters {
  std::uint64_t written = 0;
  std::uint64_t timed_out = 0;   ///< reliable writes that hit max_blocking_time
  std::uint64_t replaced = 0;    ///< pending samples replaced before they were written
  std::uint64_t errors = 0;
};

struct RobotCounters {
  TopicCounters pose, scan, map;
};

class Outbox {
 public:
  explicit Outbox(std::size_t robots);

  /// stamp_ns: CLOCK_REALTIME of the state [ns since the epoch].
  void postPose(std::size_t robot, const core::Pose2& pose_in_map_frame, std::int64_t stamp_ns);
  /// Swaps `scan` into the slot (the caller gets the previous buffer back).
  void postScan(std::size_t robot, core::LaserScan& scan, std::int64_t stamp_ns);
  /// Swaps `grid` into the slot (the caller gets the previous buffer back).
  void postMap(std::size_t robot, core::OccupancyGrid& grid, std::int64_t stamp_ns);
  void stop();

 private:
  friend class Publisher;
  struct Slots {
    bool pose_pending = false, scan_pending = false, map_pending = false;
    core::Pose2 pose;
    std::int64_t pose_stamp = 0, scan_stamp = 0, map_stamp = 0;
    core::LaserScan scan;
    core::OccupancyGrid grid;
    std::uint64_t pose_replaced = 0, scan_replaced = 0, map_replaced = 0;
  };
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::vector<Slots> slots_;
};

class Publisher {
 public:
  /// Creates the writers of every robot on `pp`. scan_period: the LaserScan
  /// scan_time field [s].
  static core::Result<std::unique_ptr<Publisher>> create(const dds::Participant& pp,
                                                         const std::vector<std::string>& robots,
                                                         double scan_period, Outbox& outbox);
  /// Writes until outbox.stop().
  void run();
  /// Valid after run() returned.
  const std::vector<RobotCounters>& counters() const { return counters_; }

 private:
  struct RobotWriters {
    RobotTopics topics;
    dds::Writer<msg::idl::PoseStamped> pose;
    dds::Writer<msg::idl::LaserScan> scan;
    dds::Writer<msg::idl::OccupancyGrid> map;
  };
  Publisher(std::vector<RobotWriters> robots, double scan_period, Outbox& outbox);
  void writeOne(std::size_t i, bool pose, bool scan, bool map);

  std::vector<RobotWriters> robots_;
  double scan_period_;
  Outbox& outbox_;
  std::vector<RobotCounters> counters_;
  // The publisher's local copies (swapped with the slots).
  std::vector<core::Pose2> pose_;
  std::vector<std::int64_t> pose_stamp_, scan_stamp_, map_stamp_;
  std::vector<core::LaserScan> scan_;
  std::vector<core::OccupancyGrid> grid_;
};

}  // namespace pecman::world
