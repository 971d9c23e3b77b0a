#include "central/planner/tree.hpp"
#include "central/planner/tree_grid.hpp"

#include <algorithm>
#include <cmath>

namespace pecman::planner {

namespace {

// Keep the grid within ~4M cells whatever the map size.
double clampedCell(const core::Box& bounds, double cell) {
  const double area = std::max(bounds.width() * bounds.height(), 1e-6);
  return std::max(std::max(cell, 1e-3), std::sqrt(area / 4.0e6));
}

int cellsAlong(double extent, double inv_cell) {
  return std::max(1, static_cast<int>(std::ceil(extent * inv_cell)));
}

}  // namespace

std::size_t treeGridCells(const core::Box& bounds, double cell) {
  const double inv = 1.0 / clampedCell(bounds, cell);
  return static_cast<std::size_t>(cellsAlong(bounds.width(), inv)) *
         static_cast<std::size_t>(cellsAlong(bounds.height(), inv));
}

Tree::Tree(const core::Box& bounds, double cell) : bounds_(bounds) {
  cell_ = clampedCell(bounds_, cell);
  inv_cell_ = 1.0 / cell_;
  nx_ = cellsAlong(bounds_.width(), inv_cell_);
  ny_ = cellsAlong(bounds_.height(), inv_cell_);
  cells_.resize(static_cast<std::size_t>(nx_) * ny_);
  bnx_ = (nx_ + kBlock - 1) / kBlock;
  bny_ = (ny_ + kBlock - 1) / kBlock;
  block_count_.assign(static_cast<std::size_t>(bnx_) * bny_, 0);
}

int Tree::cellX(double x) const {
  const double t = (x - bounds_.min.x()) * inv_cell_;
  if (!(t > 0.0)) return 0;  // also NaN
  return t < nx_ ? static_cast<int>(t) : nx_ - 1;
}

int Tree::cellY(double y) const {
  const double t = (y - bounds_.min.y()) * inv_cell_;
  if (!(t > 0.0)) return 0;
  return t < ny_ ? static_cast<int>(t) : ny_ - 1;
}

void Tree::clear() {
  for (auto& c : cells_) c.clear();
  std::fill(block_count_.begin(), block_count_.end(), 0);
  nodes_.clear();
  free_.clear();
  live_ = 0;
  max_edge_ = 0.0;
  last_subtree_id_ = 0;
}

void Tree::reserve(std::size_t n) { nodes_.reserve(n); }

NodeId Tree::add(const Vec2& p, std::int32_t tree_id) {
  NodeId n;
  if (!free_.empty()) {
    n = free_.back();
    free_.pop_back();
  } else {
    n = static_cast<NodeId>(nodes_.size());
    nodes_.emplace_back();
  }
  nodes_[n] = Node{p.x(), p.y(), kInf, 0.0, kNoNode, kNoNode, kNoNode, kNoNode, kNoNode,
                   tree_id, 0, 0};
  const int cx = cellX(p.x()), cy = cellY(p.y());
  cells_[static_cast<std::size_t>(cy) * nx_ + cx].push_back(Entry{p.x(), p.y(), n});
  ++block_count_[static_cast<std::size_t>(cy / kBlock) * bnx_ + cx / kBlock];
  ++live_;
  return n;
}

void Tree::remove(NodeId n) {
  const int cx = cellX(nodes_[n].x), cy = cellY(nodes_[n].y);
  auto& c = cells_[static_cast<std::size_t>(cy) * nx_ + cx];
  const auto it = std::find_if(c.begin(), c.end(), [n](const Entry& e) { return e.id == n; });
  if (it != c.end()) {
    *it = c.back();
    c.pop_back();
    --block_count_[static_cast<std::size_t>(cy / kBlock) * bnx_ + cx / kBlock];
  }
  Node& node = nodes_[n];
  node.tree_id = kFreeSlot;
  node.cost = kInf;
  node.parent = node.first_child = node.next_sibling = node.prev_sibling = node.old_parent = kNoNode;
  free_.push_back(n);
  --live_;
}

void Tree::link(NodeId child, NodeId parent) {
  Node& c = nodes_[child];
  Node& p = nodes_[parent];
  c.parent = parent;
  c.next_sibling = p.first_child;
  c.prev_sibling = kNoNode;
  if (p.first_child != kNoNode) nodes_[p.first_child].prev_sibling = child;
  p.first_child = child;
  const double dx = c.x - p.x, dy = c.y - p.y;
  c.len = std::sqrt(dx * dx + dy * dy);
  max_edge_ = std::max(max_edge_, c.len);
}

void Tree::flagCellsNear(const core::Segment& s, double margin) {
  if (cell_flag_.size() != cells_.size()) {
    cell_flag_.assign(cells_.size(), 0);
    block_flag_.assign(block_count_.size(), 0);
  }
  // A cell holds a point within margin of s iff its centre is within margin
  // plus half the cell diagonal (conservative by a hair).
  const double reach = margin + 0.5 * cell_ * std::sqrt(2.0) * (1.0 + 1e-9) + 1e-12;
  const int x0 = cellX(std::min(s.a.x(), s.b.x()) - margin), x1 = cellX(std::max(s.a.x(), s.b.x()) + margin);
  const int y0 = cellY(std::min(s.a.y(), s.b.y()) - margin), y1 = cellY(std::max(s.a.y(), s.b.y()) + margin);
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const Vec2 centre(bounds_.min.x() + (cx + 0.5) * cell_, bounds_.min.y() + (cy + 0.5) * cell_);
      if (core::pointSegmentDistance(centre, s) <= reach) {
        cell_flag_[static_cast<std::size_t>(cy) * nx_ + cx] = 1;
        block_flag_[static_cast<std::size_t>(cy / kBlock) * bnx_ + cx / kBlock] = 1;
      }
    }
  }
}

void Tree::unlink(NodeId child) {
  Node& c = nodes_[child];
  const NodeId p = c.parent;
  if (p == kNoNode) return;
  if (c.prev_sibling != kNoNode) {
    nodes_[c.prev_sibling].next_sibling = c.next_sibling;
  } else {
    nodes_[p].first_child = c.next_sibling;
  }
  if (c.next_sibling != kNoNode) nodes_[c.next_sibling].prev_sibling = c.prev_sibling;
  c.parent = c.next_sibling = c.prev_sibling = kNoNode;
  c.len = 0.0;
}

void Tree::propagateBelow(NodeId root) {
  forSubtree(root, [&](NodeId n) {
    if (n == root) return;
    Node& node = nodes_[n];
    const Node& par = nodes_[node.parent];
    node.cost = par.cost + node.len;
    node.tree_id = par.tree_id;
  });
}

void Tree::markSubtree(NodeId root, std::int32_t tree_id) {
  forSubtree(root, [&](NodeId n) {
    nodes_[n].tree_id = tree_id;
    nodes_[n].cost = kInf;
  });
}

void Tree::rerootAndLink(NodeId a, NodeId new_parent) {
  // Reverse the chain a -> ... -> old root. The edge cur->next becomes
  // next->cur, so its epoch moves from cur to next.
  NodeId prev = new_parent;
  NodeId cur = a;
  std::uint32_t carried = 0;
  while (cur != kNoNode) {
    const NodeId next = nodes_[cur].parent;
    const std::uint32_t edge_epoch = nodes_[cur].epoch;
    unlink(cur);
    link(cur, prev);
    if (cur != a) nodes_[cur].epoch = carried;
    carried = edge_epoch;
    prev = cur;
    cur = next;
  }
}

std::size_t Tree::gatherNear(const Vec2& p, double r, std::vector<NodeId>& ids,
                             std::vector<double>& d2s) const {
  const double r2 = r * r;
  const int x0 = cellX(p.x() - r), x1 = cellX(p.x() + r);
  const int y0 = cellY(p.y() - r), y1 = cellY(p.y() + r);
  // Upper bound of the entries scanned, so the branch-free loop below can
  // write without checks.
  std::size_t total = 0;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) total += cells_[static_cast<std::size_t>(cy) * nx_ + cx].size();
  }
  const std::size_t start = ids.size();
  if (ids.capacity() < start + total) {
    ids.reserve(2 * (start + total));
    d2s.reserve(2 * (start + total));
  }
  ids.resize(start + total);
  d2s.resize(start + total);
  NodeId* out_id = ids.data();
  double* out_d2 = d2s.data();
  std::size_t k = start;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      for (const Entry& e : cells_[static_cast<std::size_t>(cy) * nx_ + cx]) {
        const double dx = e.x - p.x(), dy = e.y - p.y();
        const double d2 = dx * dx + dy * dy;
        out_id[k] = e.id;
        out_d2[k] = d2;
        k += (d2 <= r2);
      }
    }
  }
  ids.resize(k);
  d2s.resize(k);
  return k - start;
}

std::vector<NodeId> Tree::renumber(NodeId root) {
  std::vector<NodeId> map(nodes_.size(), kNoNode);
  std::vector<NodeId> order;
  order.reserve(live_);
  forSubtree(root, [&](NodeId n) {
    map[n] = static_cast<NodeId>(order.size());
    order.push_back(n);
  });
  for (NodeId n = 0; n < static_cast<NodeId>(nodes_.size()); ++n) {
    if (map[n] == kNoNode && nodes_[n].tree_id != kFreeSlot) {
      map[n] = static_cast<NodeId>(order.size());
      order.push_back(n);
    }
  }
  auto remap = [&](NodeId id) { return id == kNoNode ? kNoNode : map[id]; };
  std::vector<Node> fresh(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    Node n = nodes_[order[i]];
    n.parent = remap(n.parent);
    n.first_child = remap(n.first_child);
    n.next_sibling = remap(n.next_sibling);
    n.prev_sibling = remap(n.prev_sibling);
    n.old_parent = remap(n.old_parent);
    fresh[i] = n;
  }
  nodes_.swap(fresh);
  free_.clear();
  for (auto& cell : cells_) {
    for (Entry& e : cell) e.id = map[e.id];
  }
  return map;
}

NodeId Tree::rootOf(NodeId n) const {
  while (nodes_[n].parent != kNoNode) n = nodes_[n].parent;
  return n;
}

NodeId Tree::nearestScan(const Vec2& p, std::int32_t tree_id) const {
  NodeId best = kNoNode;
  double best_d2 = kInf;
  for (NodeId n = 0; n < static_cast<NodeId>(nodes_.size()); ++n) {
    if (nodes_[n].tree_id != tree_id) continue;
    const double dx = nodes_[n].x - p.x(), dy = nodes_[n].y - p.y();
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2) {
      best_d2 = d2;
      best = n;
    }
  }
  return best;
}

NodeId Tree::nearestIn(const Vec2& p, std::int32_t tree_id) const {
  if (live_ < 64) return nearestScan(p, tree_id);
  NodeId best = kNoNode;
  double best_d2 = kInf;
  auto scanCell = [&](int x, int y) {
    for (const Entry& e : cells_[static_cast<std::size_t>(y) * nx_ + x]) {
      if (nodes_[e.id].tree_id != tree_id) continue;
      const double ddx = e.x - p.x(), ddy = e.y - p.y();
      const double d2 = ddx * ddx + ddy * ddy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = e.id;
      }
    }
  };
  // Distance from p to the outside of the square [lo, hi] of units (cells or
  // blocks of `unit` metres); sides at the grid's edge have nothing beyond.
  auto outside = [&](int lo_x, int hi_x, int lo_y, int hi_y, double unit, int nux, int nuy) {
    double out = kInf;
    if (lo_x > 0) out = std::min(out, p.x() - (bounds_.min.x() + lo_x * unit));
    if (hi_x < nux - 1) out = std::min(out, bounds_.min.x() + (hi_x + 1) * unit - p.x());
    if (lo_y > 0) out = std::min(out, p.y() - (bounds_.min.y() + lo_y * unit));
    if (hi_y < nuy - 1) out = std::min(out, bounds_.min.y() + (hi_y + 1) * unit - p.y());
    return out;
  };
  // 1. Rings of cells close to p (the common case: a dense tree).
  const int cx = cellX(p.x()), cy = cellY(p.y());
  constexpr int kCellRings = 3;
  for (int k = 0; k <= kCellRings; ++k) {
    for (int y = cy - k; y <= cy + k; ++y) {
      if (y < 0 || y >= ny_) continue;
      const bool full_row = (y == cy - k || y == cy + k);
      const int step = full_row ? 1 : std::max(1, 2 * k);
      for (int x = cx - k; x <= cx + k; x += step) {
        if (x >= 0 && x < nx_) scanCell(x, y);
      }
    }
    if (best != kNoNode) {
      const double out = outside(cx - k, cx + k, cy - k, cy + k, cell_, nx_, ny_);
      if (best_d2 <= out * out) return best;
    }
  }
  // 2. Rings of blocks, skipping empty ones (p far from every node).
  const int bx = cx / kBlock, by = cy / kBlock;
  const double block = cell_ * kBlock;
  const int max_ring = std::max(bnx_, bny_);
  for (int k = 0; k <= max_ring; ++k) {
    for (int y = by - k; y <= by + k; ++y) {
      if (y < 0 || y >= bny_) continue;
      const bool full_row = (y == by - k || y == by + k);
      const int step = full_row ? 1 : std::max(1, 2 * k);
      for (int x = bx - k; x <= bx + k; x += step) {
        if (x < 0 || x >= bnx_ || block_count_[static_cast<std::size_t>(y) * bnx_ + x] == 0) continue;
        const int x1 = std::min(nx_, (x + 1) * kBlock), y1 = std::min(ny_, (y + 1) * kBlock);
        for (int yy = y * kBlock; yy < y1; ++yy) {
          for (int xx = x * kBlock; xx < x1; ++xx) scanCell(xx, yy);
        }
      }
    }
    if (best != kNoNode) {
      const double out = outside(bx - k, bx + k, by - k, by + k, block, bnx_, bny_);
      if (best_d2 <= out * out) return best;
    }
  }
  return best;
}

}  // namespace pecman::planner
