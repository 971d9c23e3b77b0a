#include "central/fleet/fleet_state.hpp"

#include <cmath>

namespace pecman::fleet {

const char* toString(Liveness l) {
  switch (l) {
    case Liveness::kNoPose: return "no-pose";
    case Liveness::kAlive: return "alive";
    case Liveness::kLost: return "lost";
  }
  return "?";
}

Liveness livenessAt(std::optional<double> last_pose, double now, double timeout) {
  if (!last_pose) return Liveness::kNoPose;
  return now - *last_pose > timeout ? Liveness::kLost : Liveness::kAlive;
}

FleetState::FleetState(std::size_t robots) {
  slots_.reserve(robots);
  for (std::size_t i = 0; i < robots; ++i) slots_.push_back(std::make_unique<Slot>());
}

RobotSnapshot FleetState::snapshot(std::size_t i) const {
  std::lock_guard lock(slots_[i]->mu);
  return slots_[i]->s;
}

RobotSnapshot FleetState::poseSnapshot(std::size_t i) const {
  RobotSnapshot out;
  std::lock_guard lock(slots_[i]->mu);
  const RobotSnapshot& s = slots_[i]->s;
  out.pose_time = s.pose_time;
  out.pose = s.pose;
  out.vel = s.vel;
  out.goal = s.goal;
  out.goal_version = s.goal_version;
  out.planned_goal = s.planned_goal;
  out.at_goal = s.at_goal;
  out.coord = s.coord;
  out.coord_valid = s.coord_valid;
  return out;
}

void FleetState::setPose(std::size_t i, const core::Pose2& pose, double now) {
  constexpr double kMaxSpeed = 20.0;  // [m/s] clamp: a pose jump is not a velocity
  std::lock_guard lock(slots_[i]->mu);
  RobotSnapshot& s = slots_[i]->s;
  if (s.pose_time && now - *s.pose_time > 1e-3 && now - *s.pose_time < 1.0) {
    core::Vec2 v = (pose.position() - s.pose.position()) / (now - *s.pose_time);
    if (v.norm() > kMaxSpeed) v *= kMaxSpeed / v.norm();
    s.vel = 0.5 * s.vel + 0.5 * v;
  } else {
    s.vel = core::Vec2(0.0, 0.0);
  }
  s.pose = pose;
  s.pose_time = now;
}

void FleetState::setObstacles(std::size_t i, std::vector<core::TrackedObstacle> obstacles) {
  std::lock_guard lock(slots_[i]->mu);
  slots_[i]->s.obstacles = std::move(obstacles);
}

void FleetState::requestGoal(std::size_t i, const core::Vec2& goal) {
  std::lock_guard lock(slots_[i]->mu);
  slots_[i]->s.goal = goal;
  ++slots_[i]->s.goal_version;
}

void FleetState::setPath(std::size_t i, const std::vector<core::Vec2>& path, bool at_goal,
                         std::optional<core::Vec2> planned_goal) {
  std::lock_guard lock(slots_[i]->mu);
  slots_[i]->s.path = path;
  slots_[i]->s.at_goal = at_goal;
  slots_[i]->s.planned_goal = planned_goal;
}

void FleetState::setCoord(std::size_t i, const core::CoordCommand& cmd) {
  std::lock_guard lock(slots_[i]->mu);
  slots_[i]->s.coord = cmd;
  slots_[i]->s.coord_valid = true;
}

}  // namespace pecman::fleet
