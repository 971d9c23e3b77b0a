#include "central/planner/tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "shared/core/rng.hpp"

namespace pecman::planner {
namespace {

Tree makeTree() { return Tree(core::Box{Vec2(0, 0), Vec2(20, 20)}, 0.5); }

TEST(Tree, LinkUnlinkAndChildren) {
  Tree t = makeTree();
  const NodeId r = t.add(Vec2(1, 1), kMainTree);
  const NodeId a = t.add(Vec2(2, 1), kMainTree);
  const NodeId b = t.add(Vec2(1, 3), kMainTree);
  t.link(a, r);
  t.link(b, r);
  EXPECT_DOUBLE_EQ(t.len(a), 1.0);
  EXPECT_DOUBLE_EQ(t.len(b), 2.0);
  std::set<NodeId> kids;
  for (NodeId c = t.firstChild(r); c != kNoNode; c = t.nextSibling(c)) kids.insert(c);
  EXPECT_EQ(kids, (std::set<NodeId>{a, b}));
  t.unlink(a);
  EXPECT_EQ(t.parent(a), kNoNode);
  EXPECT_EQ(t.firstChild(r), b);
  EXPECT_EQ(t.nextSibling(b), kNoNode);
  t.unlink(a);  // unlinking a root is a no-op
  EXPECT_EQ(t.firstChild(r), b);
}

TEST(Tree, PropagateAndMarkSubtree) {
  Tree t = makeTree();
  const NodeId r = t.add(Vec2(0, 0), kMainTree);
  t.setCost(r, 0.0);
  NodeId prev = r;
  std::vector<NodeId> chain;
  for (int i = 1; i <= 5; ++i) {
    const NodeId n = t.add(Vec2(i, 0), kMainTree);
    t.link(n, prev);
    chain.push_back(n);
    prev = n;
  }
  t.propagateBelow(r);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(t.cost(chain[i]), i + 1.0);
  t.unlink(chain[2]);
  const std::int32_t id = t.newSubtreeId();
  t.markSubtree(chain[2], id);
  EXPECT_EQ(t.treeId(chain[4]), id);
  EXPECT_TRUE(std::isinf(t.cost(chain[4])));
  EXPECT_EQ(t.treeId(chain[1]), kMainTree);
}

TEST(Tree, ForSubtreeVisitsEachNodeOnceParentsFirst) {
  Tree t = makeTree();
  core::Rng rng(3);
  const NodeId r = t.add(Vec2(10, 10), kMainTree);
  std::vector<NodeId> all{r};
  for (int i = 0; i < 200; ++i) {
    const NodeId n = t.add(Vec2(rng.uniform(0, 20), rng.uniform(0, 20)), kMainTree);
    t.link(n, all[rng.below(all.size())]);
    all.push_back(n);
  }
  std::vector<NodeId> order;
  t.forSubtree(r, [&](NodeId n) { order.push_back(n); });
  ASSERT_EQ(order.size(), all.size());
  std::set<NodeId> seen;
  for (NodeId n : order) {
    if (n != r) {
      EXPECT_TRUE(seen.count(t.parent(n))) << "child before parent";
    }
    EXPECT_TRUE(seen.insert(n).second) << "visited twice";
  }
  // A subtree visit stays inside the subtree.
  const NodeId sub = all[5];
  std::size_t inside = 0;
  t.forSubtree(sub, [&](NodeId n) {
    ++inside;
    NodeId w = n;
    while (w != sub && w != kNoNode) w = t.parent(w);
    EXPECT_EQ(w, sub);
  });
  EXPECT_GE(inside, 1u);
}

TEST(Tree, RerootReversesChainAndMovesEpochs) {
  Tree t = makeTree();
  // Detached chain o <- p1 <- a (a's parent p1, p1's parent o), plus new parent m.
  const NodeId o = t.add(Vec2(1, 1), 5);
  const NodeId p1 = t.add(Vec2(2, 1), 5);
  const NodeId a = t.add(Vec2(3, 1), 5);
  const NodeId m = t.add(Vec2(3, 2), kMainTree);
  t.link(p1, o);
  t.setEpoch(p1, 11);  // edge p1-o
  t.link(a, p1);
  t.setEpoch(a, 22);   // edge a-p1
  t.rerootAndLink(a, m);
  EXPECT_EQ(t.parent(a), m);
  EXPECT_EQ(t.parent(p1), a);
  EXPECT_EQ(t.parent(o), p1);
  EXPECT_EQ(t.epoch(p1), 22u);  // edge a-p1 is now p1's parent edge
  EXPECT_EQ(t.epoch(o), 11u);   // edge p1-o is now o's parent edge
  EXPECT_DOUBLE_EQ(t.len(o), 1.0);
  EXPECT_EQ(t.rootOf(o), m);
}

TEST(Tree, RemoveReusesSlotsAndKeepsQueriesRight) {
  Tree t = makeTree();
  const NodeId a = t.add(Vec2(5, 5), kMainTree);
  const NodeId b = t.add(Vec2(6, 5), kMainTree);
  t.remove(a);
  EXPECT_EQ(t.liveCount(), 1u);
  EXPECT_FALSE(t.alive(a));
  EXPECT_EQ(t.nearestIn(Vec2(5, 5), kMainTree), b);
  const NodeId c = t.add(Vec2(1, 1), kMainTree);
  EXPECT_EQ(c, a);  // slot reused
  EXPECT_EQ(t.nearestIn(Vec2(0, 0), kMainTree), c);
}

TEST(Tree, NearestAndNearAgreeWithBruteForce) {
  for (double cell : {0.25, 1.0, 3.0}) {
    Tree t(core::Box{Vec2(0, 0), Vec2(50, 30)}, cell);
    core::Rng rng(9);
    std::vector<NodeId> ids;
    for (int i = 0; i < 3000; ++i) {
      // Clustered nodes leave big empty regions (exercises the block search).
      const double cx = (i % 3) * 20.0 + 5.0;
      ids.push_back(t.add(Vec2(std::clamp(cx + rng.normal() * 2, 0.0, 50.0),
                               std::clamp(15 + rng.normal() * 3, 0.0, 30.0)),
                          (i % 7 == 0) ? 3 : kMainTree));
    }
    for (int q = 0; q < 500; ++q) {
      const Vec2 p(rng.uniform(-2, 52), rng.uniform(-2, 32));
      NodeId best = kNoNode;
      double bd = kInf;
      std::set<NodeId> within;
      const double r = rng.uniform(0.1, 4.0);
      for (NodeId n : ids) {
        const double d = core::dist(t.pos(n), p);
        if (t.inMain(n) && d < bd) {
          bd = d;
          best = n;
        }
        if (d <= r) within.insert(n);
      }
      const NodeId got = t.nearestIn(p, kMainTree);
      ASSERT_NE(got, kNoNode);
      EXPECT_NEAR(core::dist(t.pos(got), p), bd, 1e-12) << "cell " << cell << " query " << q;
      (void)best;
      std::set<NodeId> near;
      t.forNear(p, r, [&](NodeId n, double) { near.insert(n); });
      EXPECT_EQ(near, within);
      std::vector<NodeId> gid;
      std::vector<double> gd2;
      t.gatherNear(p, r, gid, gd2);
      EXPECT_EQ(std::set<NodeId>(gid.begin(), gid.end()), within);
    }
  }
}

TEST(TreeTest, NearPolylineVisitsEachNodeWithinRadiusOnce) {
  core::Rng rng(11);
  for (double cell : {0.5, 1.0, 3.0}) {
    Tree t(core::Box{{0, 0}, {40, 30}}, cell);
    std::vector<NodeId> ids;
    for (int i = 0; i < 3000; ++i) {
      ids.push_back(t.add(Vec2(rng.uniform(0, 40), rng.uniform(0, 30)), i % 5 ? kMainTree : 2));
    }
    for (int i = 0; i < 300; i += 3) t.remove(ids[static_cast<std::size_t>(i)]);
    for (int q = 0; q < 60; ++q) {
      std::vector<Vec2> pts;
      const int n = 1 + static_cast<int>(rng.uniform(0, 12));
      for (int k = 0; k < n; ++k) pts.emplace_back(rng.uniform(-3, 43), rng.uniform(-3, 33));
      const double r = rng.uniform(0.2, 10.0);
      std::set<NodeId> want;
      for (std::size_t k = 0; k < ids.size(); ++k) {
        if (k < 300 && k % 3 == 0) continue;  // removed
        for (std::size_t s = 0; s + 1 < pts.size(); ++s) {
          if (core::pointSegmentDistance(t.pos(ids[k]), core::Segment{pts[s], pts[s + 1]}) <= r) {
            want.insert(ids[k]);
            break;
          }
        }
      }
      std::vector<NodeId> got;
      t.forNearPolyline(pts, r, [&](NodeId id) { got.push_back(id); });
      EXPECT_EQ(got.size(), std::set<NodeId>(got.begin(), got.end()).size()) << "visited twice";
      EXPECT_EQ(std::set<NodeId>(got.begin(), got.end()), want) << "cell " << cell << " query " << q;
    }
  }
}

}  // namespace
}  // namespace pecman::planner
