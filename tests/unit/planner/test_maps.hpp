// Small maps and helpers for the planner tests.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "central/planner/invariants.hpp"
#include "central/planner/planner.hpp"
#include "shared/core/walls_io.hpp"

namespace pecman::planner::testing {

using core::Segment;
using core::Vec2;

inline core::WallMap emptyMap(double w, double h) {
  return core::WallMap(core::Box{Vec2(0, 0), Vec2(w, h)});
}

inline core::WallMap buildingMap() {
  auto m = core::loadWallsFile(std::string(PECMAN_SOURCE_DIR) + "/tests/data/building41.walls");
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return std::move(m).value();
}

inline void expectTreeOk(const Planner& p, bool static_clear, const std::string& where) {
  InvariantOptions opt;
  opt.static_edges_clear = static_clear;
  const auto v = checkTree(p, opt);
  EXPECT_TRUE(v.empty()) << where << ": " << v.size() << " violations, first: " << v.front();
}

inline void expectPathOk(const Planner& p, Vec2 robot, const std::string& where,
                         const std::vector<core::Circle>& obstacles = {}) {
  const auto v = checkPath(p, p.currentPath(), robot, obstacles);
  EXPECT_TRUE(v.empty()) << where << ": " << v.front();
}

}  // namespace pecman::planner::testing
