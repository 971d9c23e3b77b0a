// The server's thread table: every thread pecman-central runs is listed
// here, once, with its name (pthread name, shown in logs and top -H), its
// role and, for planners, the robots pinned to it. FleetServer starts exactly
// these threads and no others (Cyclone's own internal threads aside).
//
//   name              role        what it does                              wakes on
//   dds-rx            kDdsRx      takes /<r>/map, tracked_pose, obstacles,  WaitSet (data, stop guard)
//                                 goal_pose; converts, transforms, stores
//   ingest            kIngest     grids -> walls -> DeltaLog (the writer)   condition variable (grid, stop)
//   plan-<robot>      kPlanner    one robot's planning cycle at control_hz  its slot deadline, stop
//   (plan-w<k>)                   (pool: the robots i with i % N == k)
//   coord             kCoord      King/flee/push at control_hz, /<r>/coord, its slot deadline, stop
//                                 wall + King markers
//   heartbeat         kHeartbeat  /central/heartbeat at heartbeat_hz,       its slot deadline, stop
//                                 malloc_trim(0) every 30 s
// Size: planners (robots, or threads.planner_workers) + 4, at most
// threads.max_threads (validated in config.cpp).
#pragma once

#include <string>
#include <vector>

#include "central/fleet/config.hpp"

namespace pecman::fleet {

enum class ThreadRole { kDdsRx, kIngest, kPlanner, kCoord, kHeartbeat };

struct ThreadSpec {
  ThreadRole role;
  std::string name;           ///< <= 15 characters
  std::vector<int> robots;    ///< kPlanner: robot indices, in cycle order
};

inline std::vector<ThreadSpec> threadTable(const FleetConfig& c) {
  std::vector<ThreadSpec> t;
  t.push_back({ThreadRole::kDdsRx, "dds-rx", {}});
  t.push_back({ThreadRole::kIngest, "ingest", {}});
  const int n = static_cast<int>(c.robots.size());
  if (c.threads.planner_workers <= 0) {
    for (int i = 0; i < n; ++i) t.push_back({ThreadRole::kPlanner, ("plan-" + c.robots[i].name).substr(0, 15), {i}});
  } else {
    const int w = std::min(c.threads.planner_workers, n);
    for (int k = 0; k < w; ++k) {
      ThreadSpec s{ThreadRole::kPlanner, "plan-w" + std::to_string(k), {}};
      for (int i = k; i < n; i += w) s.robots.push_back(i);
      t.push_back(std::move(s));
    }
  }
  t.push_back({ThreadRole::kCoord, "coord", {}});
  t.push_back({ThreadRole::kHeartbeat, "heartbeat", {}});
  return t;
}

}  // namespace pecman::fleet
