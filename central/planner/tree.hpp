// Tree: the planner's node storage — a forest of goal-rooted trees kept in
// one contiguous array of 64-byte nodes (one cache line each: tree walks touch
// every field of a node, so this beats separate arrays), with a uniform grid
// over node positions for nearest/near queries.
//
// Node ids are indices into the array; removed nodes go to a free list and
// their slots are reused, so there is no per-node heap allocation. Each node
// stores:
//   pos      position [m]
//   parent   next node towards the root (kNoNode for a root)
//   cost     cost-to-goal g along the parent chain (infinity off the main tree)
//   len      length of the edge to the parent
//   tree_id  kMainTree (0) for the goal-connected tree, > 0 for a disjoint
//            subtree cut off by pruning, kPrunedTree for a node pruned by a
//            dynamic obstacle (kept for restore)
//   epoch    walls [0, epoch) of the map have been checked against the edge
//            to the parent (see Planner for how lazy strategies use it)
//   old_parent the parent before a dynamic-obstacle cut (for restore)
// Children are kept as intrusive doubly-linked sibling lists.
//
// Not thread-safe; one planner owns one tree.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "shared/core/geometry.hpp"

namespace pecman::planner {

using core::Vec2;
using NodeId = std::int32_t;
inline constexpr NodeId kNoNode = -1;
inline constexpr std::int32_t kMainTree = 0;
inline constexpr std::int32_t kPrunedTree = -1;
inline constexpr std::int32_t kFreeSlot = -2;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

class Tree {
 public:
  Tree(const core::Box& bounds, double cell);

  void clear();
  void reserve(std::size_t n);
  /// Adds a detached node (no parent, cost infinity unless main root).
  NodeId add(const Vec2& p, std::int32_t tree_id);
  /// Frees a node; it must be detached and childless.
  void remove(NodeId n);

  std::size_t liveCount() const { return live_; }
  std::size_t slotCount() const { return nodes_.size(); }
  bool alive(NodeId n) const { return nodes_[n].tree_id != kFreeSlot; }

  Vec2 pos(NodeId n) const { return Vec2(nodes_[n].x, nodes_[n].y); }
  double x(NodeId n) const { return nodes_[n].x; }
  double y(NodeId n) const { return nodes_[n].y; }
  double cost(NodeId n) const { return nodes_[n].cost; }
  double len(NodeId n) const { return nodes_[n].len; }
  NodeId parent(NodeId n) const { return nodes_[n].parent; }
  NodeId firstChild(NodeId n) const { return nodes_[n].first_child; }
  NodeId nextSibling(NodeId n) const { return nodes_[n].next_sibling; }
  std::int32_t treeId(NodeId n) const { return nodes_[n].tree_id; }
  std::uint32_t epoch(NodeId n) const { return nodes_[n].epoch; }
  NodeId oldParent(NodeId n) const { return nodes_[n].old_parent; }
  bool inMain(NodeId n) const { return nodes_[n].tree_id == kMainTree; }

  void setCost(NodeId n, double c) { nodes_[n].cost = c; }
  void setTreeId(NodeId n, std::int32_t id) { nodes_[n].tree_id = id; }
  void setEpoch(NodeId n, std::uint32_t e) { nodes_[n].epoch = e; }
  void setOldParent(NodeId n, NodeId p) { nodes_[n].old_parent = p; }

  /// Makes `child` (detached) a child of `parent`; sets len. Costs are not
  /// touched (see propagate).
  void link(NodeId child, NodeId parent);
  /// Detaches `child` from its parent (no-op for a root).
  void unlink(NodeId child);
  /// Moves `child` under `new_parent` (unlink + link).
  void reparent(NodeId child, NodeId new_parent) {
    unlink(child);
    link(child, new_parent);
  }

  /// Calls f(n) for every node of the subtree of `root`, parents before
  /// children (pre-order, no stack: it follows child/sibling/parent links).
  /// f may change costs/ids but not the structure.
  template <class F>
  void forSubtree(NodeId root, F&& f) {
    NodeId n = root;
    while (true) {
      f(n);
      if (nodes_[n].first_child != kNoNode) {
        n = nodes_[n].first_child;
        continue;
      }
      while (n != root && nodes_[n].next_sibling == kNoNode) n = nodes_[n].parent;
      if (n == root) return;
      n = nodes_[n].next_sibling;
    }
  }

  /// Recomputes cost (parent cost + len) and copies the parent's tree id to
  /// every node below `root` (root's own values are taken as given).
  void propagateBelow(NodeId root);
  /// Sets the tree id of the whole subtree and its costs to infinity.
  void markSubtree(NodeId root, std::int32_t tree_id);
  /// Re-roots the detached subtree containing `a` at `a` (reversing the parent
  /// chain from a to the old root) and links a under `new_parent`. Edge
  /// epochs move with their edges. Costs/tree ids below are not updated.
  void rerootAndLink(NodeId a, NodeId new_parent);
  /// Renumbers the live nodes so that the subtree of `root` is laid out in
  /// pre-order (every subtree a contiguous range, so walks stream through
  /// memory), followed by all other live nodes; free slots disappear.
  /// Returns old id -> new id (kNoNode for free slots). Invalidates every
  /// NodeId held outside the tree.
  std::vector<NodeId> renumber(NodeId root);
  /// The root of n's tree (walks the parent chain).
  NodeId rootOf(NodeId n) const;
  /// A fresh disjoint-subtree id.
  std::int32_t newSubtreeId() { return ++last_subtree_id_; }

  // ---- spatial queries over live nodes ----
  /// f(NodeId, squared distance) for each live node within r of p (any tree).
  template <class F>
  void forNear(const Vec2& p, double r, F&& f) const {
    const double r2 = r * r;
    const int x0 = cellX(p.x() - r), x1 = cellX(p.x() + r);
    const int y0 = cellY(p.y() - r), y1 = cellY(p.y() + r);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        for (const Entry& e : cells_[static_cast<std::size_t>(cy) * nx_ + cx]) {
          const double dx = e.x - p.x(), dy = e.y - p.y();
          const double d2 = dx * dx + dy * dy;
          if (d2 <= r2) f(e.id, d2);
        }
      }
    }
  }
  /// Appends (id, squared distance) of every live node within r of p to the
  /// arrays (any tree; branch-free inner loop). Returns the count appended.
  std::size_t gatherNear(const Vec2& p, double r, std::vector<NodeId>& ids,
                         std::vector<double>& d2s) const;
  /// f(NodeId) for each live node in the cells overlapping the box.
  template <class F>
  void forBox(const core::Box& box, F&& f) const {
    const int x0 = cellX(box.min.x()), x1 = cellX(box.max.x());
    const int y0 = cellY(box.min.y()), y1 = cellY(box.max.y());
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        for (const Entry& e : cells_[static_cast<std::size_t>(cy) * nx_ + cx]) f(e.id);
      }
    }
  }
  /// f(NodeId) exactly once for each live node within r of the polyline
  /// `pts` (any tree). Cells that lie wholly within r of a segment are taken
  /// without per-node distance tests and not visited again for later
  /// segments, so a long path with a wide radius costs about one pass over
  /// its neighbourhood instead of one pass per segment. Uses the tree's
  /// scratch marks: not reentrant (f must not call it).
  template <class F>
  void forNearPolyline(const std::vector<Vec2>& pts, double r, F&& f) const;
  /// Nearest live node with tree id `tree_id`, or kNoNode.
  NodeId nearestIn(const Vec2& p, std::int32_t tree_id) const;
  /// Largest edge length currently in the tree is at most this (grows only).
  double maxEdge() const { return max_edge_; }
  const core::Box& bounds() const { return bounds_; }

 private:
  int cellX(double x) const;
  int cellY(double y) const;
  std::size_t cellIndex(const Vec2& p) const {
    return static_cast<std::size_t>(cellY(p.y())) * nx_ + cellX(p.x());
  }

  // Grid cells hold copies of the (immutable) node positions so that spatial
  // queries scan contiguous memory.
  struct Entry {
    double x, y;
    NodeId id;
  };
  core::Box bounds_;
  double cell_;
  double inv_cell_;
  int nx_, ny_;
  std::vector<std::vector<Entry>> cells_;

  struct Node {
    double x, y;       // position [m]
    double cost, len;  // cost-to-goal, edge length to parent
    NodeId parent, first_child, next_sibling, prev_sibling, old_parent;
    std::int32_t tree_id;
    std::uint32_t epoch;
    std::uint32_t pad;
  };
  static_assert(sizeof(Node) == 64, "one node per cache line");
  std::vector<Node> nodes_;
  std::vector<NodeId> free_;
  // Live-node counts per block of kBlock x kBlock cells, so nearest queries
  // far from every node skip empty regions quickly.
  static constexpr int kBlock = 8;
  int bnx_ = 1, bny_ = 1;
  std::vector<std::uint32_t> block_count_;
  NodeId nearestScan(const Vec2& p, std::int32_t tree_id) const;
  // Scratch marks of forNearPolyline (cells, nodes), valid when == mark_.
  mutable std::vector<std::uint32_t> cell_mark_, node_mark_;
  mutable std::uint32_t mark_ = 0;
  std::size_t live_ = 0;
  double max_edge_ = 0.0;
  std::int32_t last_subtree_id_ = 0;
};

template <class F>
void Tree::forNearPolyline(const std::vector<Vec2>& pts, double r, F&& f) const {
  if (cell_mark_.size() != cells_.size()) cell_mark_.assign(cells_.size(), 0);
  if (node_mark_.size() < nodes_.size()) node_mark_.resize(nodes_.size(), 0);
  if (++mark_ == 0) {  // wrapped: reset the marks
    std::fill(cell_mark_.begin(), cell_mark_.end(), 0);
    std::fill(node_mark_.begin(), node_mark_.end(), 0);
    mark_ = 1;
  }
  const double r2 = r * r;
  auto take = [&](NodeId id) {
    if (node_mark_[id] == mark_) return;
    node_mark_[id] = mark_;
    f(id);
  };
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const core::Segment seg{pts[i], pts[i + 1]};
    const int x0 = cellX(std::min(seg.a.x(), seg.b.x()) - r), x1 = cellX(std::max(seg.a.x(), seg.b.x()) + r);
    const int y0 = cellY(std::min(seg.a.y(), seg.b.y()) - r), y1 = cellY(std::max(seg.a.y(), seg.b.y()) + r);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        const std::size_t idx = static_cast<std::size_t>(cy) * nx_ + cx;
        if (cell_mark_[idx] == mark_ || cells_[idx].empty()) continue;
        const double lx = bounds_.min.x() + cx * cell_, ly = bounds_.min.y() + cy * cell_;
        // The distance to a segment is convex: its maximum over the cell is
        // at a corner.
        const bool whole = core::pointSegmentDistance2(Vec2(lx, ly), seg) <= r2 &&
                           core::pointSegmentDistance2(Vec2(lx + cell_, ly), seg) <= r2 &&
                           core::pointSegmentDistance2(Vec2(lx, ly + cell_), seg) <= r2 &&
                           core::pointSegmentDistance2(Vec2(lx + cell_, ly + cell_), seg) <= r2;
        if (whole) {
          cell_mark_[idx] = mark_;
          for (const Entry& e : cells_[idx]) take(e.id);
          continue;
        }
        for (const Entry& e : cells_[idx]) {
          if (node_mark_[e.id] != mark_ && core::pointSegmentDistance2(Vec2(e.x, e.y), seg) <= r2) take(e.id);
        }
      }
    }
  }
}

}  // namespace pecman::planner
