#include "tools/world/world_sim.hpp"

#include <algorithm>
#include <cmath>

#include "tools/sim/simulation_agent.hpp"
#include "tools/world/diff_drive.hpp"

namespace pecman::world {

using core::Vec2;

const char* toString(Contact::Kind k) {
  switch (k) {
    case Contact::Kind::kWall: return "wall";
    case Contact::Kind::kRobot: return "robot";
    case Contact::Kind::kPedestrian: return "pedestrian";
  }
  return "?";
}

WorldSim::WorldSim(core::WallMap walls, const std::vector<RobotParams>& robots,
                   const std::vector<core::Pose2>& starts, const std::vector<std::optional<Vec2>>& goals,
                   const PedestrianParams& peds, double goal_tolerance, sim::SolidFn walkable)
    : walls_(std::move(walls)), walkable_(std::move(walkable)), rng_(peds.seed), goal_tolerance_(goal_tolerance) {
  ped_cfg_.ped_radius = peds.radius;
  ped_cfg_.ped_speed_min = peds.speed_min;
  ped_cfg_.ped_speed_max = peds.speed_max;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotBody b;
    b.name = robots[i].name;
    b.pose = starts[i];
    b.radius = robots[i].radius;
    b.goal = goals[i];
    if (b.goal) b.stats.min_goal_distance = core::dist(b.pose.position(), *b.goal);
    robots_.push_back(std::move(b));
  }
  // Pedestrians: free points away from the robots' starts and goals (as pecman-sim).
  const core::Box bounds = walls_.bounds();
  for (int k = 0; k < peds.count; ++k) {
    sim::Pedestrian p;
    for (int attempt = 0; attempt < 1000; ++attempt) {
      p.pos = Vec2(rng_.uniform(bounds.min.x(), bounds.max.x()), rng_.uniform(bounds.min.y(), bounds.max.y()));
      bool ok = bounds.contains(p.pos, -peds.radius) && walls_.pointClear(p.pos, peds.radius + 0.1) &&
                (!walkable_ || walkable_(p.pos));
      for (const RobotBody& r : robots_) {
        ok = ok && core::dist(p.pos, r.pose.position()) > 3.0 && (!r.goal || core::dist(p.pos, *r.goal) > 2.0);
      }
      if (ok) break;
    }
    p.waypoint = p.pos;
    sim::nextPedestrianLeg(p, walls_, ped_cfg_, rng_, walkable_);
    peds_.push_back(p);
  }
  const std::size_t n = robots_.size();
  step_ds_.assign(n, 0.0);
  step_dtheta_.assign(n, 0.0);
  robot_touch_.assign(n * n, 0);
  ped_touch_.assign(n * peds_.size(), 0);
}

void WorldSim::moveRobot(std::size_t i, double ds, double dtheta) {
  RobotBody& r = robots_[i];
  if (!std::isfinite(ds) || !std::isfinite(dtheta)) return;
  const core::Pose2 next = integrateArc(r.pose, ds, dtheta);
  const Vec2 a = r.pose.position(), b = next.position();
  const bool moves = core::dist2(a, b) > 0.0;
  const bool free = !moves || (walls_.bounds().contains(b, -r.radius) && walls_.segmentClear(a, b, r.radius));
  if (free) {
    r.stats.distance += core::dist(a, b);
    r.pose = next;
    step_ds_[i] = ds;
  } else {
    r.pose.yaw = next.yaw;
    ++r.stats.wall_blocked_steps;
    if (!r.blocked) {
      ++r.stats.wall_collisions;
      contacts_.push_back(Contact{Contact::Kind::kWall, time_, i, -1, a});
    }
    step_ds_[i] = 0.0;
  }
  r.blocked = !free;
  step_dtheta_[i] = dtheta;
}

void WorldSim::walkPedestrians(double dt) {
  const double pr = ped_cfg_.ped_radius;
  for (sim::Pedestrian& p : peds_) {
    if (core::dist(p.pos, p.waypoint) < 0.2) sim::nextPedestrianLeg(p, walls_, ped_cfg_, rng_, walkable_);
    const Vec2 d = p.waypoint - p.pos;
    const double len = d.norm();
    if (len < 1e-9) {
      p.vel = Vec2(0, 0);
      continue;
    }
    const Vec2 next = p.pos + d / len * std::min(len, p.speed * dt);
    if (walls_.segmentClear(p.pos, next, pr)) {
      p.vel = (next - p.pos) / dt;
      p.pos = next;
    } else {
      p.vel = Vec2(0, 0);
      p.waypoint = p.pos;  // another direction next step
    }
  }
}

namespace {

// Robot speeds below this count as standing [m/s].
constexpr double kDrivingSpeed = 0.05;

// The robot's last step moved it towards `p` (its heading, or backwards).
bool drivingTowards(const RobotBody& r, const Vec2& p) {
  const double v = r.twist.v;
  if (std::abs(v) <= kDrivingSpeed) return false;
  const Vec2 dir = Vec2(std::cos(r.pose.yaw), std::sin(r.pose.yaw)) * (v > 0.0 ? 1.0 : -1.0);
  return dir.dot(p - r.pose.position()) > 0.0;
}

}  // namespace

void WorldSim::countContacts() {
  const std::size_t n = robots_.size(), np = peds_.size();
  for (std::size_t i = 0; i < n; ++i) {
    RobotBody& a = robots_[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      RobotBody& b = robots_[j];
      const double gap = core::dist(a.pose.position(), b.pose.position()) - a.radius - b.radius;
      a.stats.min_robot_gap = std::min(a.stats.min_robot_gap, gap);
      b.stats.min_robot_gap = std::min(b.stats.min_robot_gap, gap);
      const bool touch = gap < -1e-9;
      char& was = robot_touch_[i * n + j];
      if (touch) {
        ++a.stats.robot_contact_steps;
        ++b.stats.robot_contact_steps;
        if (!was) {
          ++a.stats.robot_contacts;
          ++b.stats.robot_contacts;
          contacts_.push_back(Contact{Contact::Kind::kRobot, time_, i, static_cast<int>(j), a.pose.position()});
        }
      }
      was = touch;
    }
    for (std::size_t k = 0; k < np; ++k) {
      const double gap = core::dist(a.pose.position(), peds_[k].pos) - a.radius - ped_cfg_.ped_radius;
      a.stats.min_pedestrian_gap = std::min(a.stats.min_pedestrian_gap, gap);
      const bool touch = gap < -1e-9;
      char& was = ped_touch_[i * np + k];
      if (touch) {
        ++a.stats.pedestrian_contact_steps;
        if (!was) {
          ++a.stats.pedestrian_contacts;
          if (drivingTowards(a, peds_[k].pos)) ++a.stats.pedestrian_contacts_driving;
          contacts_.push_back(Contact{Contact::Kind::kPedestrian, time_, i, static_cast<int>(k), a.pose.position()});
        }
      }
      was = touch;
    }
  }
}

void WorldSim::finishStep(double dt) {
  walkPedestrians(dt);
  time_ += dt;
  ++steps_;
  countContacts();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotBody& r = robots_[i];
    r.twist = dt > 0.0 ? core::Twist2{step_ds_[i] / dt, step_dtheta_[i] / dt} : core::Twist2{};
    step_ds_[i] = step_dtheta_[i] = 0.0;
    if (!r.goal) continue;
    const double d = core::dist(r.pose.position(), *r.goal);
    r.stats.min_goal_distance = std::min(r.stats.min_goal_distance, d);
    if (!r.stats.reached && d <= goal_tolerance_) {
      r.stats.reached = true;
      r.stats.reached_t = time_;
    }
  }
}

void WorldSim::bodiesAround(std::size_t i, double range, std::vector<core::Circle>& out) const {
  out.clear();
  const Vec2 c = robots_[i].pose.position();
  for (const sim::Pedestrian& p : peds_) {
    if (core::dist(p.pos, c) <= range + ped_cfg_.ped_radius) out.push_back(core::Circle{p.pos, ped_cfg_.ped_radius});
  }
  for (std::size_t j = 0; j < robots_.size(); ++j) {
    if (j == i) continue;
    const RobotBody& b = robots_[j];
    if (core::dist(b.pose.position(), c) <= range + b.radius) out.push_back(core::Circle{b.pose.position(), b.radius});
  }
}

void WorldSim::drainContacts(std::vector<Contact>& out) {
  out.insert(out.end(), contacts_.begin(), contacts_.end());
  contacts_.clear();
}

}  // namespace pecman::world
