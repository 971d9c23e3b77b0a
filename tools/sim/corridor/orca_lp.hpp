// The linear programs of ORCA (van den Berg, Guy, Lin, Manocha: "Reciprocal
// n-body collision avoidance", ISRR 2009/2011), written for this project.
//
// A velocity constraint is a half-plane {v : n . v >= c} with a unit normal
// n. solveLp2 finds the velocity closest to a preferred one (or furthest in
// a direction) inside a speed disc and all half-planes, adding constraints
// one at a time (each violated one moves the optimum onto its boundary line,
// a 1-D problem). When that is infeasible, solveLp3 finds the velocity that
// minimises the largest penetration into the soft constraints while keeping
// the first `hard` ones (the walls) satisfied: the "3-D" program of the paper,
// solved as a sequence of 2-D programs over bisector half-planes.
//
// Pure functions; no allocation except the scratch vector solveLp3 fills.
#pragma once

#include <span>
#include <vector>

#include "shared/core/geometry.hpp"

namespace pecman::sim::corridor {

using core::Vec2;

struct HalfPlane {
  Vec2 n{1.0, 0.0};  ///< unit normal pointing into the allowed side
  double c = 0.0;    ///< allowed: n . v >= c
  double violation(const Vec2& v) const { return c - n.dot(v); }  ///< > 0: violated
};

/// Minimises |v - pref| (or, if `maximise_along`, maximises v . pref for a
/// unit `pref`) over |v| <= max_speed and all `planes`. Returns the number of
/// planes satisfied in order: planes.size() on success, else the index of
/// the first plane that made the problem infeasible (`v` then holds the
/// optimum of the planes before it).
std::size_t solveLp2(std::span<const HalfPlane> planes, double max_speed, const Vec2& pref,
                     bool maximise_along, Vec2& v);

/// Called when solveLp2 failed at index `first_failed` (>= hard): keeps
/// planes [0, hard) hard and minimises the largest violation of the others.
/// `v` is the input guess and the output. `scratch` is reused storage.
void solveLp3(std::span<const HalfPlane> planes, std::size_t hard, std::size_t first_failed,
              double max_speed, Vec2& v, std::vector<HalfPlane>& scratch);

}  // namespace pecman::sim::corridor
