// Private parts of FleetServer shared by server*.cpp (not installed API).
#pragma once

#include <optional>
#include <string>

#include "central/fleet/log.hpp"
#include "central/fleet/robot_planner.hpp"
#include "central/fleet/server.hpp"
#include "shared/core/progress_watch.hpp"
#include "shared/msg/types.hpp"

namespace pecman::fleet {

/// Rate-limits one kind of warning: the first, then at most one per
/// `period` seconds with the count suppressed in between.
class LogThrottle {
 public:
  void warn(double now, const std::string& text, double period = 5.0) {
    if (last_ && now - *last_ < period) {
      ++suppressed_;
      return;
    }
    log::warn(suppressed_ > 0 ? text + " (" + std::to_string(suppressed_) + " similar suppressed)" : text);
    last_ = now;
    suppressed_ = 0;
  }

 private:
  std::optional<double> last_;
  std::uint64_t suppressed_ = 0;
};

/// The received topics of one robot (index into RobotIo::throttle).
enum RxTopic : std::size_t { kRxPose = 0, kRxMap = 1, kRxObstacles = 2, kRxGoal = 3 };

struct FleetServer::RobotIo {
  std::string name;
  std::string frame;  // "<robot>/map"
  std::optional<dds::Reader<msg::idl::OccupancyGrid>> map;
  std::optional<dds::Reader<msg::idl::PoseStamped>> pose;
  std::optional<dds::Reader<msg::idl::ObstacleArray>> obstacles;
  std::optional<dds::Reader<msg::idl::PoseStamped>> goal;
  std::optional<dds::Writer<msg::idl::Path>> plan;
  std::optional<dds::Writer<msg::idl::CoordCommand>> coord;
  LogThrottle throttle[4];  // dds-rx thread only; per topic (RxTopic)
};

struct FleetServer::Planning {
  int robot = 0;
  std::unique_ptr<RobotPlanner> planner;
  std::uint64_t goal_version = 0;
  Liveness liveness = Liveness::kNoPose;
  double last_publish = -1e9;
  bool published_empty = false;
  double last_markers = -1e9;
  std::vector<PeerView> peers;
  std::vector<planner::Obstacle> obstacles;
  std::vector<core::Vec2> robot_frame_path;
  std::vector<core::Segment> edges;
  core::ProgressWatch progress;  // stuck episodes, logged
};

}  // namespace pecman::fleet
