#include "central/planner/invariants.hpp"

#include <cmath>
#include <sstream>

namespace pecman::planner {
namespace {

class Reporter {
 public:
  Reporter(std::vector<std::string>& out, std::size_t max) : out_(out), max_(max) {}
  template <class... A>
  void operator()(const A&... parts) {
    if (out_.size() >= max_) return;
    std::ostringstream os;
    (os << ... << parts);
    out_.push_back(os.str());
  }

 private:
  std::vector<std::string>& out_;
  std::size_t max_;
};

}  // namespace

std::vector<std::string> checkTree(const Planner& planner, const InvariantOptions& opt) {
  std::vector<std::string> out;
  Reporter report(out, opt.max_reports);
  const Tree& t = planner.tree();
  const NodeId goal = planner.goalNode();
  if (goal == kNoNode || !t.alive(goal)) {
    report("goal node missing");
    return out;
  }
  if (t.parent(goal) != kNoNode || !t.inMain(goal) || t.cost(goal) != 0.0) {
    report("goal node is not the main root with cost 0");
  }
  std::size_t live = 0;
  for (NodeId n = 0; n < static_cast<NodeId>(t.slotCount()); ++n) {
    if (!t.alive(n)) continue;
    ++live;
    const NodeId p = t.parent(n);
    for (NodeId c = t.firstChild(n); c != kNoNode; c = t.nextSibling(c)) {
      if (!t.alive(c) || t.parent(c) != n) report("node ", n, ": child ", c, " does not point back");
    }
    if (t.treeId(n) == kPrunedTree) {
      if (p != kNoNode || t.firstChild(n) != kNoNode) report("pruned node ", n, " is linked");
      continue;
    }
    if (p == kNoNode) {
      if (n != goal && t.treeId(n) == kMainTree) report("node ", n, " is a main-tree root but not the goal");
      continue;
    }
    if (!t.alive(p)) {
      report("node ", n, ": parent ", p, " is not alive");
      continue;
    }
    bool listed = false;
    for (NodeId c = t.firstChild(p); c != kNoNode; c = t.nextSibling(c)) listed |= (c == n);
    if (!listed) report("node ", n, " is missing from its parent's child list");
    if (std::abs(t.len(n) - core::dist(t.pos(n), t.pos(p))) > opt.tol) {
      report("node ", n, ": stored edge length differs from the distance");
    }
    if (t.treeId(n) != t.treeId(p)) report("node ", n, ": tree id differs from its parent's");
    if (!t.inMain(n)) {
      if (std::isfinite(t.cost(n))) report("node ", n, " off the main tree has a finite cost");
      continue;
    }
    const double expect = t.cost(p) + t.len(n);
    if (std::abs(t.cost(n) - expect) > opt.tol * std::max(1.0, expect)) {
      report("node ", n, ": cost ", t.cost(n), " != parent cost + edge ", expect);
    }
    NodeId walk = n;
    std::size_t steps = 0;
    while (t.parent(walk) != kNoNode && steps <= t.slotCount()) {
      walk = t.parent(walk);
      ++steps;
    }
    if (walk != goal) report("node ", n, ": parent chain does not reach the goal");
    if (opt.static_edges_clear &&
        !planner.map().segmentClear(t.pos(n), t.pos(p), planner.params().clearance - opt.tol)) {
      report("edge ", n, "->", p, " comes within the clearance of a known wall");
    }
  }
  if (live != t.liveCount()) report("live node count ", t.liveCount(), " != ", live, " counted");
  return out;
}

std::vector<std::string> checkPath(const Planner& planner, const Path& path, Vec2 robot,
                                   const std::vector<core::Circle>& obstacles) {
  std::vector<std::string> out;
  Reporter report(out, 20);
  const Tree& t = planner.tree();
  if (!path.ok()) {
    report("no path");
    return out;
  }
  if (core::dist(path.points.front(), robot) > 1e-9) report("path does not start at the robot");
  if (path.nodes.empty() || path.nodes.back() != planner.goalNode()) {
    report("path does not end at the goal node");
  }
  if (path.points.size() != path.nodes.size() + 1) report("points/nodes size mismatch");
  for (std::size_t i = 0; i < path.nodes.size(); ++i) {
    const NodeId n = path.nodes[i];
    if (!t.alive(n) || !t.inMain(n)) report("path node ", n, " is not on the main tree");
    if (i + 1 < path.nodes.size() && t.parent(n) != path.nodes[i + 1]) {
      report("path step ", i, " is not a tree edge");
    }
  }
  const double clearance = planner.params().clearance;
  const double robot_clear =
      std::min(clearance, std::max(0.0, planner.map().nearestWallDistance(robot) - 1e-3));
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const double c = (i == 0 ? robot_clear : clearance) - 1e-9;
    if (!planner.map().segmentClear(path.points[i], path.points[i + 1], c)) {
      report("path segment ", i, " comes within the clearance of a wall");
    }
    for (const core::Circle& o : obstacles) {
      if (core::pointSegmentDistance(o.c, core::Segment{path.points[i], path.points[i + 1]}) < o.r) {
        report("path segment ", i, " crosses an obstacle");
      }
    }
  }
  return out;
}

}  // namespace pecman::planner
