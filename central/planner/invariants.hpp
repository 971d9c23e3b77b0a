// Structural checks of a planner's tree, for tests, fuzzing and debugging.
// Each returns human-readable violations (empty = all hold). O(n * depth).
#pragma once

#include <string>
#include <vector>

#include "central/planner/planner.hpp"

namespace pecman::planner {

struct InvariantOptions {
  /// Also require that no main-tree edge comes within clearance of a known
  /// wall (holds after Eager or Full repair, not for lazy strategies).
  bool static_edges_clear = false;
  double tol = 1e-6;
  std::size_t max_reports = 20;
};

/// Parent/child links, costs (cost == parent cost + edge length), tree ids,
/// every main-tree node's chain reaching the goal, and optionally static
/// validity of all main-tree edges.
std::vector<std::string> checkTree(const Planner& planner, const InvariantOptions& opt = {});

/// The path starts at `robot`, ends at the goal, follows main-tree nodes
/// (never a pruned one), and every segment keeps the clearance from every
/// known wall (the first, robot-to-tree, segment the robot's own clearance)
/// and from the given obstacle discs.
std::vector<std::string> checkPath(const Planner& planner, const Path& path, Vec2 robot,
                                   const std::vector<core::Circle>& obstacles = {});

}  // namespace pecman::planner
