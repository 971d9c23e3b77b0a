#include "tools/sim/corridor/orca.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pecman::sim::corridor {

namespace {
Vec2 rotLeft(const Vec2& d) { return Vec2(-d.y(), d.x()); }
}  // namespace

core::Result<void> OrcaParams::validate() const {
  auto bad = [](const char* key, const char* what) {
    return core::makeError(std::string("orca parameter '") + key + "' " + what);
  };
  if (!std::isfinite(time_horizon) || time_horizon <= 0.0) return bad("time_horizon", "must be > 0 s");
  if (!std::isfinite(time_horizon_obst) || time_horizon_obst <= 0.0) {
    return bad("time_horizon_obst", "must be > 0 s");
  }
  if (!std::isfinite(neighbor_dist) || neighbor_dist <= 0.0) {
    return bad("neighbor_dist", "must be > 0 m");
  }
  if (max_neighbors < 0) return bad("max_neighbors", "must be >= 0");
  if (!std::isfinite(radius_margin) || radius_margin < 0.0) {
    return bad("radius_margin", "must be >= 0 m");
  }
  return {};
}

HalfPlane Orca::agentPlane(const OrcaAgent& a, const OrcaAgent& b, double radius_sum, double tau,
                           double dt, double share) {
  const Vec2 p = b.pos - a.pos;          // relative position
  const Vec2 vr = a.vel - b.vel;         // relative velocity
  const double R = radius_sum;
  const double d2 = p.squaredNorm();
  Vec2 u, n;
  if (d2 > R * R) {
    // Truncated cone: the cut-off disc (centre p/tau, radius R/tau) and two legs.
    const Vec2 w = vr - p / tau;
    const double wl2 = w.squaredNorm();
    const double wp = w.dot(p);
    if (wp < 0.0 && wp * wp > R * R * wl2) {
      const double wl = std::sqrt(wl2);
      n = w / wl;
      u = (R / tau - wl) * n;
    } else {
      const double leg = std::sqrt(d2 - R * R);
      Vec2 dir;  // along the leg, away from the apex
      if (core::cross(p, w) > 0.0) {
        dir = Vec2(p.x() * leg - p.y() * R, p.x() * R + p.y() * leg) / d2;  // left leg
        n = rotLeft(dir);
      } else {
        dir = Vec2(p.x() * leg + p.y() * R, -p.x() * R + p.y() * leg) / d2;  // right leg
        n = -rotLeft(dir);
      }
      u = vr.dot(dir) * dir - vr;
    }
  } else {
    // Already overlapping: leave the disc of radius R/dt around p/dt.
    const Vec2 w = vr - p / dt;
    const double wl = w.norm();
    if (wl > 1e-12) {
      n = w / wl;
    } else {
      n = d2 > 0.0 ? Vec2(-p / std::sqrt(d2)) : Vec2(1.0, 0.0);  // straight away from B
    }
    u = (R / dt - wl) * n;
  }
  return HalfPlane{n, n.dot(a.vel + share * u)};
}

HalfPlane Orca::wallPlane(const Vec2& pos, double radius, const Vec2& q, double tau, double dt) {
  const Vec2 off = pos - q;
  const double d = off.norm();
  const Vec2 n = d > 1e-12 ? Vec2(off / d) : Vec2(1.0, 0.0);
  if (d > radius) return HalfPlane{n, -(d - radius) / tau};
  return HalfPlane{n, (radius - d) / dt};
}

void Orca::addWalls(const OrcaAgent& a, const core::WallMap& walls, double dt) {
  const double r = a.radius + params_.radius_margin;
  const double reach = r + a.max_speed * params_.time_horizon_obst;
  const core::Box box{a.pos - Vec2(reach, reach), a.pos + Vec2(reach, reach)};
  walls.wallsNear(box, wall_ids_);
  for (const std::uint32_t id : wall_ids_) {
    const core::Segment& s = walls.wall(id);
    const Vec2 q = s.at(core::closestParam(s, a.pos));
    if (core::dist(q, a.pos) > reach) continue;
    planes_.push_back(wallPlane(a.pos, r, q, params_.time_horizon_obst, dt));
  }
}

void Orca::addNeighbours(std::span<const OrcaAgent> agents, std::size_t i, double dt) {
  const OrcaAgent& a = agents[i];
  near_.clear();
  for (std::size_t j = 0; j < agents.size(); ++j) {
    if (j == i || !agents[j].active) continue;
    const double d = core::dist(a.pos, agents[j].pos);
    if (d < params_.neighbor_dist) near_.emplace_back(d, j);
  }
  std::sort(near_.begin(), near_.end());
  const std::size_t k = std::min(near_.size(), static_cast<std::size_t>(params_.max_neighbors));
  for (std::size_t m = 0; m < k; ++m) {
    const OrcaAgent& b = agents[near_[m].second];
    const double R = a.radius + b.radius + 2.0 * params_.radius_margin;
    planes_.push_back(agentPlane(a, b, R, params_.time_horizon, dt, b.reciprocal ? 0.5 : 1.0));
  }
}

Vec2 Orca::velocity(std::span<const OrcaAgent> agents, std::size_t i, const core::WallMap* walls,
                    double dt) {
  const OrcaAgent& a = agents[i];
  planes_.clear();
  if (walls != nullptr) addWalls(a, *walls, dt);
  hard_ = planes_.size();
  addNeighbours(agents, i, dt);
  Vec2 v;
  const std::size_t ok = solveLp2(planes_, a.max_speed, a.pref_vel, false, v);
  if (ok == planes_.size()) return v;
  if (ok < hard_) {
    // The walls alone cannot be satisfied (squeezed): everything is soft.
    solveLp3(planes_, 0, ok, a.max_speed, v, scratch_);
    return v;
  }
  solveLp3(planes_, hard_, ok, a.max_speed, v, scratch_);
  return v;
}

}  // namespace pecman::sim::corridor
