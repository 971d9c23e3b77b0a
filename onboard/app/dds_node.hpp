// DdsNode and PerceptionNode: the two DDS threads of pecman-onboard.
//
// Design: one participant (owned by the app), two Cyclone waitsets, each
// with its own thread, so a slow map conversion never delays the
// heartbeat/plan path:
//  * DdsNode (thread "pecman-dds"): readers /<robot>/plan, /<robot>/coord,
//    /<robot>/tracked_pose, /central/heartbeat, /<robot>/estop. Callbacks
//    validate and convert each sample straight into a preallocated
//    Channels slot (convert.hpp) stamped with its CLOCK_MONOTONIC receive
//    time. The waitset wait is bounded by dds.publish_period / the next
//    heartbeat, after which it publishes /<robot>/estop_state (on every
//    change of the control loop's StatusSnapshot) and /<robot>/heartbeat
//    (every dds.heartbeat_period), and logs state changes.
//  * PerceptionNode (thread "pecman-percept"): readers /<robot>/scan and
//    /<robot>/map. A map becomes the WallMap of occupied-cell segments
//    (grid_walls.hpp; allocates, once per map); each scan goes to the
//    control loop (stop-zone check) and through the ResidualTracker
//    (allocation-free) against that WallMap at the latest pose; the
//    confirmed tracks are published on /<robot>/obstacles (map frame, the
//    scan's stamp) and handed to the control loop.
// Stopping: requestStop() (any thread) triggers the waitsets' guard
// conditions; the run functions return at once.
// Cyclone allocates while it deserialises samples; our callbacks copy into
// fixed-capacity slots and preallocated outgoing samples.
#pragma once

#include <atomic>
#include <memory>
#include <optional>

#include "onboard/app/channels.hpp"
#include "onboard/app/config.hpp"
#include "onboard/app/convert.hpp"
#include "onboard/app/log.hpp"
#include "onboard/app/reject_counter.hpp"
#include "shared/core/wall_map.hpp"
#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/dds/waitset.hpp"
#include "shared/perception/residual_tracker.hpp"

namespace pecman::onboard::app {

class DdsNode {
 public:
  static core::Result<std::unique_ptr<DdsNode>> create(const OnboardConfig& c,
                                                       const dds::Participant& pp, Channels& ch,
                                                       const Logger& log);
  /// Thread body: dispatch + publish until requestStop().
  core::Result<void> run();
  void requestStop() { ws_.requestStop(); }
  std::uint64_t heartbeatsSent() const { return hb_seq_; }
  /// Samples rejected so far (bad content or frame; the exit stats).
  struct Rejected {
    std::uint64_t plans = 0, poses = 0, coord = 0, central = 0;
  };
  Rejected rejected() const {
    return Rejected{bad_plan_.count(), bad_pose_.count(), bad_coord_.count(), bad_central_.count()};
  }

 private:
  DdsNode(const OnboardConfig& c, Channels& ch, const Logger& log, dds::WaitSet ws);
  core::Result<void> attach();
  void onPlan();
  void onPose();
  void onCoord();
  void onCentral();
  void onEstop();
  void publish(double now, bool final_beat);
  void logStatus(const StatusSnapshot& s);
  void logMalformedEStop(const StatusSnapshot& s);

  const OnboardConfig& c_;
  Channels& ch_;
  const Logger& log_;
  dds::WaitSet ws_;
  std::optional<dds::Reader<msg::idl::Path>> plan_;
  std::optional<dds::Reader<msg::idl::PoseStamped>> pose_;
  std::optional<dds::Reader<msg::idl::CoordCommand>> coord_;
  std::optional<dds::Reader<msg::idl::Heartbeat>> central_;
  std::optional<dds::Reader<msg::idl::Bool>> estop_;
  std::optional<dds::Writer<msg::idl::EstopState>> estop_state_;
  std::optional<dds::Writer<msg::idl::Heartbeat>> heartbeat_;
  HeartbeatMsg hb_msg_;
  EstopStateMsg estop_msg_;
  std::uint64_t hb_seq_ = 0;
  double next_hb_ = 0.0;
  bool published_once_ = false;
  StatusSnapshot last_;  // last published / logged
  RejectCounter bad_plan_, bad_pose_, bad_coord_, bad_central_;
  std::uint64_t malformed_estop_logged_ = 0;  // malformed EStop frames already logged
  double malformed_estop_log_t_ = -1e300;     // [s] snapshot time of that log line
};

struct PerceptionStats {
  std::uint64_t scans = 0;
  std::uint64_t maps = 0;
  std::uint64_t obstacle_msgs = 0;
  std::uint32_t walls = 0;
  double last_map_ms = 0.0;
};

class PerceptionNode {
 public:
  static core::Result<std::unique_ptr<PerceptionNode>> create(const OnboardConfig& c,
                                                              const dds::Participant& pp,
                                                              Channels& ch, const Logger& log);
  core::Result<void> run() { return ws_.run(); }
  void requestStop() { ws_.requestStop(); }
  const PerceptionStats& stats() const { return stats_; }
  std::uint64_t rejectedScans() const { return bad_scan_.count(); }
  std::uint64_t rejectedMaps() const { return bad_map_.count(); }

 private:
  PerceptionNode(const OnboardConfig& c, Channels& ch, const Logger& log, dds::WaitSet ws);
  void onMap();
  void onScan();

  const OnboardConfig& c_;
  Channels& ch_;
  const Logger& log_;
  dds::WaitSet ws_;
  std::optional<dds::Reader<msg::idl::LaserScan>> scan_;
  std::optional<dds::Reader<msg::idl::OccupancyGrid>> map_;
  std::optional<dds::Writer<msg::idl::ObstacleArray>> obstacles_;
  perception::ResidualTracker tracker_;
  std::optional<core::WallMap> walls_;
  core::WallMap no_walls_;
  core::LaserScan scan_buf_;
  msg::RosTime scan_stamp_;
  ObstacleMsg obstacle_msg_;
  PoseSlot pose_;
  PerceptionStats stats_;
  RejectCounter bad_scan_, bad_map_;
};

}  // namespace pecman::onboard::app
