#include "tools/sim/result_json.hpp"

namespace pecman::sim {

nlohmann::json toJson(const TrialResult& r, bool timing) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["strategy"] = r.strategy;
  j["mode"] = r.mode;
  j["success"] = r.success;
  j["team_time_s"] = r.team_time_s;
  nlohmann::json times = nlohmann::json::array();
  nlohmann::json agents = nlohmann::json::array();
  for (const AgentResult& a : r.agents) {
    times.push_back(a.time_s);
    agents.push_back({{"reached", a.reached},
                      {"time_s", a.time_s},
                      {"distance_m", a.distance_m},
                      {"rebuilds", a.rebuilds},
                      {"replans", a.replans},
                      {"static_repairs", a.static_repairs},
                      {"static_skipped", a.static_skipped},
                      {"replan_ms", timing ? a.replan_ms : 0.0},
                      {"wall_collisions", a.wall_collisions},
                      {"ped_collisions", a.ped_collisions},
                      {"robot_collisions", a.robot_collisions},
                      {"ped_contacts", a.ped_contacts},
                      {"robot_contacts", a.robot_contacts},
                      {"walls_discovered", a.walls_discovered},
                      {"walls_received", a.walls_received},
                      {"stopped_steps", a.stopped_steps},
                      {"stuck_episodes", a.stuck_episodes},
                      {"stuck_s", a.stuck_s}});
    if (r.faults) {
      agents.back()["faults"] = {{"shares_offered", a.faults.shares_offered},
                                 {"shares_dropped", a.faults.shares_dropped},
                                 {"obstacle_updates_dropped", a.faults.obstacle_updates_dropped},
                                 {"planner_killed_s", a.faults.planner_killed_s},
                                 {"estop_s", a.faults.estop_s},
                                 {"estop_steps", a.faults.estop_steps}};
    }
  }
  j["agent_time_s"] = times;
  j["rebuilds"] = r.rebuilds;
  j["replans"] = r.replans;
  j["replan_ms_total"] = timing ? r.replan_ms_total : 0.0;
  j["collisions"] = r.collisions;
  j["ped_collisions"] = r.ped_collisions;
  j["robot_collisions"] = r.robot_collisions;
  j["ped_contacts"] = r.ped_contacts;
  j["robot_contacts"] = r.robot_contacts;
  j["stuck_agents"] = r.stuck_agents;
  j["steps"] = r.steps;
  j["wall_ms"] = timing ? r.wall_ms : 0.0;
  j["agents"] = agents;
  return j;
}

}  // namespace pecman::sim
