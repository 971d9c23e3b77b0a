// dds-rx thread: WaitSet callbacks. Every sample is validated by the msg
// conversions (NaN, sizes, limits) and its frame checked; a bad sample is
// logged (poses and obstacles rate-limited per robot and topic) and dropped, and nothing else changes.
#include "central/fleet/server_internal.hpp"
#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"

namespace pecman::fleet {

void FleetServer::reject(std::size_t i, const char* topic, const std::string& why) {
  counters_.rejected.fetch_add(1, std::memory_order_relaxed);
  const std::string t(topic);
  const std::string text = "/" + io_[i]->name + "/" + t + ": sample rejected: " + why;
  if (t == "goal_pose" || t == "map") {
    log::error(text);  // a user's request, or a rare (~1 Hz) map: always said
    return;
  }
  const std::size_t k = t == "tracked_pose" ? kRxPose : kRxObstacles;  // 20 Hz streams: throttled
  io_[i]->throttle[k].warn(now(), text);
}

void FleetServer::onPose(std::size_t i) {
  RobotIo& io = *io_[i];
  auto r = io.pose->take([&](const msg::idl::PoseStamped& m, const dds::SampleInfo&) {
    auto p = msg::fromDds(m, limits_);
    if (!p) return reject(i, "tracked_pose", p.error().message);
    core::Pose2 pose;
    if (p->header.frame_id == io.frame) {
      pose = frames_[i].toShared(p->value);
    } else if (p->header.frame_id == config_.planning_frame) {
      pose = p->value;
    } else {
      return reject(i, "tracked_pose", "frame_id '" + p->header.frame_id + "' (expected '" + io.frame + "')");
    }
    state_.setPose(i, pose, now());
    counters_.poses.fetch_add(1, std::memory_order_relaxed);
  });
  if (!r) reject(i, "tracked_pose", r.error().message);
}

void FleetServer::onMap(std::size_t i) {
  RobotIo& io = *io_[i];
  std::optional<core::OccupancyGrid> latest;
  auto r = io.map->take([&](const msg::idl::OccupancyGrid& m, const dds::SampleInfo&) {
    auto g = msg::fromDds(m, limits_);
    if (!g) return reject(i, "map", g.error().message);
    if (g->header.frame_id != io.frame && g->header.frame_id != config_.planning_frame) {
      return reject(i, "map", "frame_id '" + g->header.frame_id + "' (expected '" + io.frame + "')");
    }
    // A grid already in the planning frame: undo T_i so ingest's T_i maps it back.
    if (g->header.frame_id == config_.planning_frame) g->value.origin = frames_[i].toRobot(g->value.origin);
    latest = std::move(g->value);
    counters_.maps.fetch_add(1, std::memory_order_relaxed);
  });
  if (!r) reject(i, "map", r.error().message);
  if (!latest) return;
  {
    std::lock_guard l(grid_mu_);
    grids_[i] = std::move(latest);  // a newer whole map supersedes an unprocessed older one
    grid_pending_ = true;
  }
  grid_cv_.notify_one();
}

void FleetServer::onObstacles(std::size_t i) {
  RobotIo& io = *io_[i];
  std::optional<std::vector<core::TrackedObstacle>> latest;
  auto r = io.obstacles->take([&](const msg::idl::ObstacleArray& m, const dds::SampleInfo&) {
    auto o = msg::fromDds(m, limits_);
    if (!o) return reject(i, "obstacles", o.error().message);
    const bool robot_frame = o->header.frame_id == io.frame;
    if (!robot_frame && o->header.frame_id != config_.planning_frame) {
      return reject(i, "obstacles", "frame_id '" + o->header.frame_id + "' (expected '" + io.frame + "')");
    }
    std::vector<core::TrackedObstacle> v = std::move(o->value);
    if (robot_frame) {
      for (auto& t : v) t = frames_[i].toShared(t);
    }
    latest = std::move(v);
    counters_.obstacles.fetch_add(1, std::memory_order_relaxed);
  });
  if (!r) reject(i, "obstacles", r.error().message);
  if (latest) state_.setObstacles(i, std::move(*latest));
}

void FleetServer::onGoal(std::size_t i) {
  RobotIo& io = *io_[i];
  auto r = io.goal->take([&](const msg::idl::PoseStamped& m, const dds::SampleInfo&) {
    auto p = msg::fromDds(m, limits_);
    if (!p) {
      counters_.goal_errors.fetch_add(1, std::memory_order_relaxed);
      return reject(i, "goal_pose", p.error().message);
    }
    core::Vec2 goal;
    if (p->header.frame_id == config_.planning_frame || p->header.frame_id.empty()) {
      goal = p->value.position();
    } else if (p->header.frame_id == io.frame) {
      goal = frames_[i].toShared(p->value.position());
    } else {
      counters_.goal_errors.fetch_add(1, std::memory_order_relaxed);
      return reject(i, "goal_pose", "frame_id '" + p->header.frame_id + "' (expected '" + config_.planning_frame +
                                        "' or '" + io.frame + "')");
    }
    counters_.goals.fetch_add(1, std::memory_order_relaxed);
    log::info(io.name + ": goal request (" + std::to_string(goal.x()) + ", " + std::to_string(goal.y()) + ")");
    state_.requestGoal(i, goal);  // validated (bounds, walls) by the robot's planner thread
  });
  if (!r) reject(i, "goal_pose", r.error().message);
}

}  // namespace pecman::fleet
