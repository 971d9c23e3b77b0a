#include "tools/demo/demo_metrics.hpp"

#include <csignal>
#include <cstring>
#include <fstream>
#include <regex>

namespace pecman::demo {

nlohmann::json onboardEstops(const std::string& log_path) {
  nlohmann::json by_reason = nlohmann::json::object();
  int total = 0;
  std::ifstream in(log_path);
  std::string line;
  // "... E-STOP: e-stop at t=812.314: central heartbeat lost (0.151 s > 0.150 s); reasons 0x002; ..."
  static const std::regex re("E-STOP: e-stop at t=[-0-9.]+: ([^(;]+)");
  while (std::getline(in, line)) {
    if (line.find("E-STOP:") == std::string::npos) continue;
    ++total;
    std::smatch m;
    std::string reason = "unknown";
    if (std::regex_search(line, m, re)) {
      reason = m[1].str();
      while (!reason.empty() && reason.back() == ' ') reason.pop_back();
    }
    by_reason[reason] = by_reason.value(reason, 0) + 1;
  }
  return {{"count", total}, {"by_reason", by_reason}};
}

nlohmann::json centralTotals(const std::string& log_path, const std::vector<DemoRobot>& robots) {
  nlohmann::json out = nlohmann::json::object();
  for (const DemoRobot& r : robots) out[r.name] = {{"rebuilds", 0}, {"forced_rebuilds", 0}, {"replans", 0}, {"static_repairs", 0}, {"reports", 0}};
  static const std::regex re(
      "(\\w+): planner totals: rebuilds ([0-9]+) \\(forced ([0-9]+)\\), replans ([0-9]+), static repairs ([0-9]+)");
  std::ifstream in(log_path);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, re) || !out.contains(m[1].str())) continue;
    auto& j = out[m[1].str()];
    j["rebuilds"] = j["rebuilds"].get<int>() + std::stoi(m[2].str());
    j["forced_rebuilds"] = j["forced_rebuilds"].get<int>() + std::stoi(m[3].str());
    j["replans"] = j["replans"].get<int>() + std::stoi(m[4].str());
    j["static_repairs"] = j["static_repairs"].get<int>() + std::stoi(m[5].str());
    j["reports"] = j["reports"].get<int>() + 1;
  }
  return out;
}

namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

nlohmann::json processesJson(const ChildSet& children, const RunFacts& f) {
  nlohmann::json arr = nlohmann::json::array();
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Child& c = children[i];
    // Clean: the last incarnation exited with status 0 after SIGTERM, within the grace time.
    const bool clean = (c.exited && c.exit_code == 0 && !c.killed_after_grace) || c.fault_killed;
    nlohmann::json j = {{"name", c.spec.name},
                        {"starts", c.starts},
                        {"exit_code", c.exit_code},
                        {"exit_signal", c.exit_signal ? nlohmann::json(strsignal(c.exit_signal)) : nlohmann::json(nullptr)},
                        {"clean_exit", clean},
                        {"killed_by_fault", c.fault_killed},
                        {"stop_s", c.stop_seconds},
                        {"killed_after_grace", c.killed_after_grace},
                        {"log", c.spec.log_path}};
    if (i < f.rss.size()) {
      j["rss_kb"] = {{"first", f.rss[i].first_kb}, {"max", f.rss[i].max_kb}, {"last", f.rss[i].last_kb}, {"samples", f.rss[i].samples}};
    }
    arr.push_back(j);
  }
  return arr;
}

}  // namespace

nlohmann::json buildMetrics(const DemoOptions& o, const DemoWorld& w, const RunLayout& l, const ChildSet& children,
                            const RunFacts& f) {
  nlohmann::json m;
  const nlohmann::json ws = readJson(l.world + "/world-summary.json");
  const double t0_world = ws.is_object() ? ws.value("start_realtime_s", -1.0) : -1.0;
  const nlohmann::json central = centralTotals(l.logs + "/central.log", w.robots);
  bool all_reached = true;
  double team_end = -1.0, team_start = -1.0;
  nlohmann::json robot_time = nlohmann::json::object(), reached = nlohmann::json::object(),
                 per_robot = nlohmann::json::object(), estops_per = nlohmann::json::object(),
                 replans_per = nlohmann::json::object();
  int estops_total = 0, replans_total = 0, wall_collisions = 0, robot_contacts = 0, ped_contacts = 0,
      ped_contacts_driving = 0;
  nlohmann::json by_reason = nlohmann::json::object();
  nlohmann::json min_robot_gap = nullptr, min_ped_gap = nullptr;  // null: nothing to measure
  const auto lower = [](nlohmann::json& acc, const nlohmann::json& v) {
    if (v.is_number() && (!acc.is_number() || v.get<double>() < acc.get<double>())) acc = v;
  };
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    const std::string& name = w.robots[i].name;
    const RobotView& v = f.view.robots[i];
    nlohmann::json wr = nullptr;
    if (ws.is_object()) {
      for (const auto& r : ws["robots"]) {
        if (r.value("name", "") == name) wr = r;
      }
    }
    const bool ok = wr.is_object() && wr.value("reached_goal", false);
    all_reached = all_reached && ok;
    reached[name] = ok;
    double end = -1.0;
    if (ok && t0_world > 0 && wr["reached_t"].is_number()) end = t0_world + wr["reached_t"].get<double>();
    else if (v.reached_t > 0) end = v.reached_t;
    robot_time[name] = (end > 0 && v.first_plan_t > 0) ? nlohmann::json(end - v.first_plan_t) : nlohmann::json(nullptr);
    if (end > 0) team_end = std::max(team_end, end);
    if (v.first_plan_t > 0) team_start = team_start < 0 ? v.first_plan_t : std::min(team_start, v.first_plan_t);
    const nlohmann::json e = onboardEstops(l.logs + "/onboard-" + name + ".log");
    estops_per[name] = e["count"];
    estops_total += e["count"].get<int>();
    for (const auto& [k, n] : e["by_reason"].items()) by_reason[k] = by_reason.value(k, 0) + n.get<int>();
    const nlohmann::json& c = central[name];
    replans_per[name] = c["replans"];
    replans_total += c["replans"].get<int>();
    const int wc = wr.is_object() ? wr.value("wall_collisions", 0) : 0;
    wall_collisions += wc;
    const int rc = wr.is_object() ? wr.value("robot_contacts", 0) : 0;
    const int pc = wr.is_object() ? wr.value("pedestrian_contacts", 0) : 0;
    const int pcd = wr.is_object() ? wr.value("pedestrian_contacts_driving", 0) : 0;
    robot_contacts += rc;
    ped_contacts += pc;
    ped_contacts_driving += pcd;
    const nlohmann::json rgap = wr.is_object() ? wr.value("min_robot_gap_m", nlohmann::json(nullptr)) : nullptr;
    const nlohmann::json pgap = wr.is_object() ? wr.value("min_pedestrian_gap_m", nlohmann::json(nullptr)) : nullptr;
    lower(min_robot_gap, rgap);
    lower(min_ped_gap, pgap);
    per_robot[name] = {{"reached_goal", ok},
                       {"first_plan_realtime_s", v.first_plan_t},
                       {"distance_m", wr.is_object() ? wr.value("distance_m", 0.0) : 0.0},
                       {"min_goal_distance_m", wr.is_object() ? wr.value("min_goal_distance", -1.0) : -1.0},
                       {"wall_collisions", wc},
                       {"pedestrian_contacts", pc},
                       {"pedestrian_contacts_driving", pcd},
                       {"robot_contacts", rc},
                       {"min_robot_gap_m", rgap},
                       {"min_pedestrian_gap_m", pgap},
                       {"estops", e},
                       {"estop_onsets_seen_on_dds", v.estop_onsets},
                       {"resets_requested", i < f.resets_per_robot.size() ? f.resets_per_robot[i] : 0},
                       {"planner", c},
                       {"plans_received", v.plans},
                       {"plan_changes", v.plan_changes},
                       {"empty_plans", v.empty_plans}};
  }
  bool processes_ok = true;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Child& c = children[i];
    processes_ok = processes_ok && ((c.exited && c.exit_code == 0 && !c.killed_after_grace) || c.fault_killed);
  }
  m["success"] = (all_reached && processes_ok && f.end_reason == "all reached") ||
                 (o.patrol && processes_ok && f.end_reason == "patrol done");
  if (o.patrol) m["patrol_legs"] = f.patrol_legs;
  m["fault_test_done"] = f.end_reason == "fault test done";
  m["end_reason"] = f.end_reason;
  m["team_time_s"] = (all_reached && team_end > 0 && team_start > 0) ? nlohmann::json(team_end - team_start) : nlohmann::json(nullptr);
  m["robot_time_s"] = robot_time;
  m["reached_goal"] = reached;
  m["estops"] = estops_total;
  m["estops_by_reason"] = by_reason;
  m["estops_per_robot"] = estops_per;
  m["replans"] = replans_total;
  m["replans_per_robot"] = replans_per;
  m["wall_collisions"] = wall_collisions;
  m["robot_contacts"] = robot_contacts / 2;  // each onset is counted by both robots
  m["pedestrian_contacts"] = ped_contacts;
  m["pedestrian_contacts_driving"] = ped_contacts_driving;
  m["min_robot_gap_m"] = min_robot_gap;
  m["min_pedestrian_gap_m"] = min_ped_gap;
  m["resets_requested"] = f.resets_sent;
  m["all_processes_exited_cleanly"] = processes_ok;
  m["elapsed_s"] = f.elapsed_s;
  m["robots"] = per_robot;
  m["processes"] = processesJson(children, f);
  m["faults"] = f.faults;
  m["run"] = {{"scenario", w.name},
              {"robots", o.robots},
              {"seed", o.seed},
              {"pedestrians", o.pedestrians},
              {"time_limit_s", o.time_limit},
              {"domain_id", l.domain},
              {"dds_drop", o.dds_drop},
              {"auto_reset", o.auto_reset},
              {"settings", o.clearance || o.zone_estops ? "shipped config/*.yaml with overrides" : "shipped config/*.yaml"},
              {"clearance_override", o.clearance ? nlohmann::json(*o.clearance) : nlohmann::json(nullptr)},
              {"zone_estops_override", o.zone_estops ? nlohmann::json(*o.zone_estops) : nlohmann::json(nullptr)},
              {"fleet_start_realtime_s", f.fleet_start_real},
              {"world_start_realtime_s", t0_world},
              {"world_skipped_steps", ws.is_object() ? ws.value("skipped_steps", 0) : 0},
              {"world_cpu_percent", ws.is_object() ? ws.value("cpu_percent", 0.0) : 0.0}};
  return m;
}

}  // namespace pecman::demo
