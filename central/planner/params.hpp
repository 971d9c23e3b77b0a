// Planner parameters. Defaults are the values of the PECMAN paper and the
// SMART paper (docs/PARAMETERS.md lists each with its source); the ones the
// papers leave unstated are the project's documented choices.
#pragma once

#include <cstdint>
#include <string>

#include "shared/core/result.hpp"

namespace pecman::planner {

/// How the tree is repaired when new static walls become known (PECMAN Phase 3).
enum class Strategy : std::uint8_t {
  kFullRebuild,  ///< new tree from scratch for every new structure
  kEager,        ///< check all edges, prune, reconnect at hot nodes, rewire
  kLazyEager,    ///< Eager, but only when the current path is blocked
  kSwift,        ///< only edges within swift_radius of the path, only when blocked
};

const char* toString(Strategy s);
/// Parses "full", "eager", "lazy-eager", "swift" (case-sensitive).
core::Result<Strategy> parseStrategy(const std::string& name);

struct Params {
  // --- RRT* -------------------------------------------------------------
  double step = 1.0;            ///< steering step and cap on the near radius [m]
  double clearance = 0.5;       ///< robot radius: edges keep this distance to walls [m]
  double gamma_factor = 1.1;    ///< multiplier on the RRT* gamma* (OMPL's rewire factor)
  int iterations = 5000;        ///< samples per (re)build
  /// Growth order. true: the samples of a (re)build are drawn as one batch
  /// and inserted nearest-to-the-goal first (each insertion a full RRT*
  /// extend: choose-parent + rewire; samples without a valid parent get one
  /// retry after the batch). Cost propagation then touches small subtrees
  /// only: measured 5x faster on 160K-node trees with equal or lower path
  /// cost. false: the classic one-sample-at-a-time random order.
  bool ordered_batches = true;
  double node_cell = 0.0;       ///< node-grid cell [m]; 0 = step / 2
  double attach_radius = 0.0;   ///< robot-to-tree attach search radius [m]; 0 = 2 * step
  /// A rewire must lower a node's cost by more than this fraction of the step
  /// (1e-3: 1 mm for a 1 m step). Near-zero gains otherwise re-propagate
  /// costs through huge subtrees for no visible benefit; measured: the same
  /// path costs, 3x faster growth on 160K-node trees (docs/BENCHMARKS.md).
  double rewire_min_gain = 1e-3;

  // --- SMART dynamic obstacles ------------------------------------------
  double t_rh = 0.8;            ///< LRZ time horizon [s]: LRZ radius = t_rh * robot speed
  double t_oh = 0.4;            ///< OHZ time horizon [s]: OHZ = t_oh * |v_obs| + r_obs + clearance
  double min_lrz = 1.0;         ///< LRZ floor [m] (a stopped robot still looks around)
  double lsr_dynamic = 16.0;    ///< largest hot-node search radius for dynamic repair [m]
  int fallback_samples = 300;   ///< random samples near the robot before giving up

  // --- PECMAN static repair -----------------------------------------------
  Strategy strategy = Strategy::kLazyEager;
  double lsr_static = 80.0;     ///< hot-node search radius for static repair [m]
  double swift_radius = 10.0;   ///< Swift scans edges within this distance of the path [m]
  int cascade_budget = 256;     ///< nodes the rewiring cascade visits after a reconnection

  bool operator==(const Params&) const = default;

  /// Empty if valid, else a message naming the first bad field.
  core::Result<void> validate() const;
  double rewireGain() const { return rewire_min_gain * step; }
  double nodeCell() const { return node_cell > 0.0 ? node_cell : 0.5 * step; }
  double attachRadius() const { return attach_radius > 0.0 ? attach_radius : 2.0 * step; }
};

}  // namespace pecman::planner
