// Planner: a goal-rooted RRT* tree that is morphed (SMART) instead of rebuilt.
//
// One Planner per robot. It owns the robot's known wall map and its tree.
// Per control step the caller does
//   onWalls(new_walls, robot)              when the map grew (Phase 3, static)
//   onObstacles(obstacles, robot, speed)   every step (SMART, dynamic)
//   currentPath()                          the path to follow
// Every call returns a report with counts and the time it took (timing uses
// the injected clock and never influences a decision, so runs with the same
// seed are identical).
//
// Static repair (walls never move): edges that come within `clearance` of a
// new wall are pruned permanently; nodes inside are deleted. Lazy strategies
// (LazyEager, Swift) leave unchecked edges behind; each edge remembers up to
// which wall it was checked (its epoch), so a path is always verified before
// it is returned. When a lazily left invalid edge is found where the
// strategy's repair cannot fix it, the planner does (and counts) a full
// rebuild.
//
// Dynamic obstacles (pedestrians, other robots): nodes inside an Obstacle
// Hazard Zone are pruned (kept for restore), edges through it are cut, the
// robot's subtree is reconnected at the best hot node, and everything is
// restored once the obstacle has moved on.
//
// Pure: no threads, no IO, no clock reads except the optional clock.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "central/planner/params.hpp"
#include "central/planner/tree.hpp"
#include "shared/core/clock.hpp"
#include "shared/core/rng.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::planner {

/// A dynamic obstacle as the planner sees it.
struct Obstacle {
  Vec2 pos{0.0, 0.0};
  Vec2 vel{0.0, 0.0};   ///< [m/s]
  double radius = 0.3;  ///< [m]
};

struct Path {
  std::vector<Vec2> points;   ///< robot position first, goal last; empty: no path
  std::vector<NodeId> nodes;  ///< tree nodes from the attach node to the goal
  double cost = kInf;         ///< length of the polyline [m]
  bool ok() const { return !points.empty(); }
};

struct GrowReport {
  int iterations = 0;
  int added = 0;
  double micros = 0.0;
};

struct RepairReport {
  int new_walls = 0;
  bool skipped = false;       ///< lazy strategy: path not blocked, nothing scanned
  bool path_blocked = false;  ///< the current path crossed a new wall
  int edges_checked = 0;
  int nodes_removed = 0;      ///< deleted because they lie inside a wall
  int edges_cut = 0;
  int reconnections = 0;
  bool rebuild = false;       ///< a full rebuild happened in this call
  bool path_found = false;
  double micros = 0.0;
};

struct MorphReport {
  int cpr = 0;                ///< obstacles whose OHZ meets the LRZ
  bool replanned = false;     ///< the path was invalid and the tree was morphed
  int nodes_pruned = 0;
  int edges_cut = 0;
  int restored = 0;
  int reconnections = 0;
  int samples = 0;            ///< fallback samples added
  int static_repairs = 0;     ///< lazily left invalid edges met on the path
  bool rebuild = false;
  bool stopped = false;       ///< no valid path this step: the robot must stop
  double micros = 0.0;
};

/// Totals since construction.
struct Counters {
  int rebuilds = 0;           ///< full rebuilds (strategy Full, or forced by invalid edges)
  int forced_rebuilds = 0;    ///< of those, forced by lazily left invalid edges / failed repair
  int rebuilds_static_bite = 0;   ///< forced: a lazily left invalid edge on the repaired path
  int rebuilds_disconnected = 0;  ///< forced: no repair could reconnect the robot
  int replans = 0;            ///< dynamic morphs (path invalid in the LRZ)
  int static_repairs = 0;     ///< static repairs performed (not skipped)
  int static_skipped = 0;     ///< lazy strategy decided the path was not blocked
  double replan_micros = 0.0; ///< time in onWalls + onObstacles calls that changed the tree
};

class Planner {
 public:
  /// `known` is the robot's map at start (often empty); `goal` must be inside
  /// its bounds (use goalError() first). Builds the initial tree.
  Planner(const Params& params, core::WallMap known, Vec2 goal, core::Rng& rng,
          const core::Clock* clock = nullptr);

  /// A copy that samples from `rng` and repairs with `strategy`. For a
  /// planner that has done nothing since construction (the initial tree does
  /// not depend on the strategy): the copy then is exactly the planner
  /// constructed with that strategy, provided `rng` is in the state this
  /// planner's generator was left in by the construction.
  Planner cloneWith(Strategy strategy, core::Rng& rng) const {
    Planner copy(*this);
    copy.params_.strategy = strategy;
    copy.rng_ = &rng;
    return copy;
  }

  /// Why `goal` cannot be planned to in `map` with `params`, or empty.
  static core::Result<void> goalError(const Params& params, const core::WallMap& map, Vec2 goal);

  const Params& params() const { return params_; }
  const core::WallMap& map() const { return map_; }
  const Tree& tree() const { return tree_; }
  Vec2 goal() const { return goal_; }
  NodeId goalNode() const { return goal_node_; }
  const Counters& counters() const { return counters_; }
  const Path& currentPath() const { return path_; }
  /// Walls [0, verifiedEpoch()) have been checked against every edge.
  std::uint32_t verifiedEpoch() const { return global_epoch_; }

  /// Runs `iterations` RRT* samples on the main tree.
  GrowReport grow(int iterations);
  /// Grows until the main tree has `nodes` nodes (or max_iterations samples).
  GrowReport growToNodes(std::size_t nodes, int max_iterations);
  /// Discards the tree and grows a new one (params.iterations samples).
  GrowReport rebuild();

  /// New walls entered the map (Phase 3). Walls are clipped to the bounds.
  RepairReport onWalls(std::span<const core::Segment> walls, Vec2 robot);
  /// Dynamic obstacles this step; also re-validates and refreshes currentPath().
  MorphReport onObstacles(std::span<const Obstacle> obstacles, Vec2 robot, double robot_speed);

  /// Near radius the RRT* formula gives for the current tree size [m].
  double nearRadius() const;

 private:
  enum class Extract : std::uint8_t { kOk, kNoAttach, kStaticBlocked, kDynamicBlocked };
  /// A hazard zone: every point closer than `r` to the segment `axis`. The
  /// OHZ disc has a zero-length axis; see computeZones for the other shapes.
  struct Zone {
    core::Segment axis;
    double r = 0.0;
    bool contains(const Vec2& p) const { return core::pointSegmentDistance2(p, axis) < r * r; }
    bool hits(const Vec2& a, const Vec2& b) const {
      return core::segmentsCloserThan(core::Segment{a, b}, axis, r);
    }
    core::Box box(double margin) const {
      const double m = r + margin;
      return core::Box{Vec2(std::min(axis.a.x(), axis.b.x()) - m, std::min(axis.a.y(), axis.b.y()) - m),
                       Vec2(std::max(axis.a.x(), axis.b.x()) + m, std::max(axis.a.y(), axis.b.y()) + m)};
    }
  };

  // planner.cpp (tree growth)
  NodeId insertSample(const Vec2& sample, bool check_zones);
  void gatherMain(const Vec2& at, double r);  // main-tree nodes within r -> cand_
  bool chooseParentAndLink(NodeId n, bool check_zones);
  void rewireAround(NodeId n, bool check_zones);
  Vec2 sampleFree();
  void relayout();  // Tree::renumber + remap every id the planner holds
  void growBatch(int iterations, GrowReport& rep);

  // path.cpp
  /// How extract looks for the node the robot attaches to. kAll: every
  /// candidate, best first (kNoAttach means none can be attached to).
  /// kCheapest: only the 64 cheapest per search radius, a quick probe whose
  /// kNoAttach may be wrong (the cheapest may all lie behind a wall).
  enum class AttachSearch : std::uint8_t { kAll, kCheapest };
  Extract extract(Vec2 robot, Path& out, NodeId* blocked_child = nullptr,
                  AttachSearch search = AttachSearch::kAll);
  bool edgeStaticClear(NodeId child);
  bool segmentZonesClear(const Vec2& a, const Vec2& b) const;
  bool segmentClear(const Vec2& a, const Vec2& b) const;
  bool attachClear(const Vec2& robot, const Vec2& n) const;
  double robotClearance(const Vec2& robot) const;

  // repair.cpp
  void scanAllPending(RepairReport& rep);
  void scanNearPath(const Path& path, RepairReport& rep);
  void updateWallFlags();
  bool checkEdgeAgainst(NodeId n, std::uint32_t first_wall, RepairReport& rep);
  void cutStatic(NodeId n, RepairReport& rep);
  void deleteNodeInWall(NodeId n, RepairReport& rep);
  void reconnectOrphans(Vec2 robot, RepairReport& rep);
  bool handleStaticBlock(Vec2 robot, const Path& blocked, RepairReport& rep);
  void forceRebuild(bool bite);

  // morph.cpp
  void computeZones(std::span<const Obstacle> obstacles, Vec2 robot, double robot_speed);
  int restoreDynamic();
  bool lrzPathBlocked(Vec2 robot) const;
  void pruneZones(MorphReport& rep);
  bool hotNodeRepair(Vec2 robot, Vec2 centre, double max_radius);
  bool hotNodeRings(Vec2 robot, Vec2 centre, double max_radius);
  bool joinRobotSubtree(Vec2 robot, NodeId a, NodeId b);
  int fallbackSamples(Vec2 robot);
  void rewireCascade(NodeId root);
  bool improveParent(NodeId v);
  double lazyCost(NodeId n);  // improvePath's exact on-demand cost (improve.cpp)
  void improvePath();
  void pushImprovements(std::vector<NodeId>& seeds);
  bool attachToBestParent(NodeId n);
  void cutDynamic(NodeId n);

  Params params_;
  core::WallMap map_;
  Vec2 goal_;
  core::Rng* rng_;
  const core::Clock* clock_;
  Tree tree_;
  NodeId goal_node_ = kNoNode;
  std::uint32_t global_epoch_ = 0;
  // Swift: the tree cells within flag_margin_ of walls [0, flagged_walls_)
  // are flagged (Tree::flagCellsNear); nodes elsewhere cannot conflict with
  // a known wall, so the near-path scan skips them.
  double flag_margin_ = 0.0;
  std::size_t flagged_walls_ = 0;
  double gamma_ = 1.0;

  Path path_;
  Counters counters_;
  std::vector<Zone> zones_;
  double lrz_ = 0.0;
  Vec2 robot_{0.0, 0.0};
  Vec2 block_point_{0.0, 0.0};     // where the last extraction met an invalid edge
  bool rebuild_futile_ = false;   // last forced rebuild found no path; wait for new walls
  int stuck_calls_ = 0;           // consecutive onObstacles calls without a path
  static constexpr int kStuckCalls = 40;  // then a rebuild is tried (2 s at 20 Hz)

  std::vector<NodeId> orphans_;    // static cut roots awaiting reconnection
  std::vector<NodeId> dyn_pruned_; // nodes pruned by OHZs
  std::vector<NodeId> dyn_roots_;  // subtree roots cut by OHZs (old_parent set)
  // scratch (kept to avoid allocation in hot paths)
  struct Candidate {
    double key;
    NodeId node;
    double dist;
  };
  std::vector<Candidate> cand_;
  std::vector<NodeId> scratch_;
  // improvePath's deferred cost propagation (improve.cpp). Per-slot marks:
  // dirty[n] == call: n improved in this call (its own cost exact, its
  // subtree's stale); memo_gen[n] == gen: memo_cost[n] is n's exact cost.
  struct Lazy {
    std::vector<std::uint32_t> dirty, memo_gen;
    std::vector<double> memo_cost;
    std::vector<std::uint8_t> memo_derived;
    std::vector<NodeId> chain, improved;
    std::uint32_t call = 0, gen = 0;
    bool any_dirty = false;
  } lazy_;
  std::vector<NodeId> near_ids_;
  std::vector<double> search_dist_;   // hot-node search scratch, valid where stamp_ matches
  std::vector<NodeId> search_from_;
  std::size_t last_hot_expansions_ = 0;
  std::vector<double> near_d2_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t stamp_value_ = 0;
};

}  // namespace pecman::planner
