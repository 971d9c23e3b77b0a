// Recorder: the ground-truth/debug output of `pecman-world --record DIR`.
//
// Files (world frame "map", metres/radians, sim time t [s] since start):
//   poses.csv        t,robot,x,y,yaw,v,w,blocked     one row per robot every record_period
//   pedestrians.csv  t,id,x,y                        same period
//   collisions.csv   t,robot,kind,other,x,y          every contact onset (kind wall|robot|pedestrian)
//   walls.txt        the true walls (walls text format, shared/core/walls_io.hpp)
//   world-summary.json  written at exit (see writeSummary)
// Plain buffered stdio; the physics thread calls it (small rows, 10 Hz).
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shared/core/result.hpp"
#include "tools/world/world_sim.hpp"

namespace pecman::world {

class Recorder {
 public:
  /// Creates DIR (and parents) and the files. Error names the path.
  static core::Result<std::unique_ptr<Recorder>> open(const std::string& dir, const WorldSim& world);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void sample(const WorldSim& world);
  void contact(const WorldSim& world, const Contact& c);
  /// Writes DIR/world-summary.json (and flushes everything).
  core::Result<void> writeSummary(const nlohmann::json& summary);
  const std::string& dir() const { return dir_; }

 private:
  Recorder(std::string dir, std::FILE* poses, std::FILE* peds, std::FILE* collisions);
  std::string dir_;
  std::FILE* poses_;
  std::FILE* peds_;
  std::FILE* collisions_;
};

/// The per-robot part of the summary: name, goal, reached_goal, reached_t,
/// min_goal_distance, distance_m, final pose, wall_collisions,
/// wall_blocked_steps, robot_contacts, robot_contact_steps,
/// pedestrian_contacts, pedestrian_contact_steps.
nlohmann::json robotSummary(const RobotBody& r);

}  // namespace pecman::world
