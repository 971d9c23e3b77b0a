// ORCA: Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin,
// Manocha 2011), the reactive baseline of the corridor stress test. Written
// for this project from the paper's description (no RVO2 code).
//
// Agents are discs. For each neighbour B of agent A (nearest first, within
// neighbor_dist, at most max_neighbors) the truncated velocity obstacle of B
// for the horizon time_horizon gives the smallest change u of the relative
// velocity that leaves it; A takes half of it: ORCA_A|B = {v : (v - (v_A +
// u/2)) . n >= 0} with n the outward normal at the closest boundary point.
// Overlapping discs use the time step instead of the horizon (resolve within
// one step).
//
// Walls (a simpler, documented treatment than the paper's polygon obstacles):
// each wall segment within reach contributes one hard half-plane built from
// its point q closest to the agent: with d = |p_A - q| and n = (p_A - q)/d the
// agent may close in on q at most at (d - r)/time_horizon_obst,
//   n . v >= -(d - r) / time_horizon_obst        (d > r)
//   n . v >=  (r - d) / dt                        (d <= r: back out now)
// i.e. the velocity obstacle of the wall's tangent line through q. It is
// exact for a straight wall and conservative at convex corners.
//
// The new velocity minimises |v - v_pref| subject to |v| <= max_speed and all
// half-planes (solveLp2); if the agent half-planes are infeasible, the one
// that least penetrates them (solveLp3) with the walls kept hard. If even the
// walls alone are infeasible every plane is treated as soft.
//
// Pure: no threads, no clocks; the caller steps time.
#pragma once

#include <span>
#include <vector>

#include "shared/core/result.hpp"
#include "shared/core/wall_map.hpp"
#include "tools/sim/corridor/orca_lp.hpp"

namespace pecman::sim::corridor {

struct OrcaParams {
  double time_horizon = 2.0;       ///< tau for other agents [s]
  double time_horizon_obst = 1.0;  ///< tau for walls [s]
  double neighbor_dist = 8.0;      ///< neighbours farther than this are ignored [m]
  int max_neighbors = 10;
  double radius_margin = 0.0;      ///< added to every radius (a safety margin) [m]
  core::Result<void> validate() const;
};

struct OrcaAgent {
  Vec2 pos{0.0, 0.0};
  Vec2 vel{0.0, 0.0};        ///< current velocity [m/s]
  Vec2 pref_vel{0.0, 0.0};   ///< preferred velocity [m/s]
  double radius = 0.5;       ///< [m]
  double max_speed = 2.5;    ///< [m/s]
  bool active = true;        ///< inactive agents are ignored (not neighbours)
  /// false: a static neighbour (e.g. parked at its goal) that will not take
  /// its half of the avoidance; the others then take all of it.
  bool reciprocal = true;
};

class Orca {
 public:
  explicit Orca(const OrcaParams& params) : params_(params) {}

  /// New velocity of agents[i] for a step of dt seconds.
  Vec2 velocity(std::span<const OrcaAgent> agents, std::size_t i, const core::WallMap* walls,
                double dt);
  /// The half-planes of the last velocity() call: walls first (hardCount()).
  std::span<const HalfPlane> planes() const { return planes_; }
  std::size_t hardCount() const { return hard_; }

  /// ORCA half-plane of A induced by B (pure; exposed for tests).
  /// `share` is A's part of the avoidance (0.5 reciprocal, 1 if B will not move).
  static HalfPlane agentPlane(const OrcaAgent& a, const OrcaAgent& b, double radius_sum, double tau,
                              double dt, double share = 0.5);
  /// Wall half-plane from the closest point q of a wall (pure; see above).
  static HalfPlane wallPlane(const Vec2& pos, double radius, const Vec2& q, double tau, double dt);

 private:
  void addWalls(const OrcaAgent& a, const core::WallMap& walls, double dt);
  void addNeighbours(std::span<const OrcaAgent> agents, std::size_t i, double dt);

  OrcaParams params_;
  std::vector<HalfPlane> planes_;
  std::vector<HalfPlane> scratch_;
  std::vector<std::uint32_t> wall_ids_;
  std::vector<std::pair<double, std::size_t>> near_;
  std::size_t hard_ = 0;
};

}  // namespace pecman::sim::corridor
