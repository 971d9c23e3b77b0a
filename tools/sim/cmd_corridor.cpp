// pecman-sim corridor: the narrow-corridor stress test (PECMAN Fig. 5,
// issue 4): Global King sequencing vs the ORCA reactive baseline.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tools/sim/cli_args.hpp"
#include "tools/sim/commands.hpp"
#include "tools/sim/corridor/corridor_render.hpp"
#include "tools/sim/corridor/corridor_trial.hpp"

namespace pecman::tools {
namespace {

constexpr const char* kHelp =
    R"(usage: pecman-sim corridor --agents N --trials N --policy king|orca|none --seed K --out DIR
                          [--render] [--deadlock-s T] [--time-limit S] [--iterations N]
                          [--flee-radius M] [--push-distance M] [--scatter-step M]
                          [--orca-tau S] [--orca-tau-obst S] [--orca-margin M] [--jobs J]
                          [--quiet]

A 2 m wide, 8 m long corridor between two 8 x 10 m rooms; N agents (2..8)
enter from both ends, each with a goal in the other room. Trial i uses seed
K + i (start/goal jitter, planner sampling, King tie draws). A trial fails on
deadlock: no agent got 0.1 m closer to its goal for T seconds (default 10).
Writes DIR/summary.json; --render also writes the 8-panel snapshot figure
(DIR/corridor_<policy>_snapshots.png) and an animation (DIR/corridor_<policy>
.mp4, or .avi) of the first trial. --jobs J runs J trials at a time (threads;
the results do not depend on J).
)";

struct Options {
  sim::corridor::TrialConfig cfg;
  int trials = 0;
  std::uint64_t seed = 0;
  std::string out;
  bool render = false;
  bool quiet = false;
  int jobs = 1;
};

Options parse(int argc, char** argv) {
  CliArgs a(argc, argv, 2);
  Options o;
  auto& c = o.cfg;
  const auto agents = a.integer("--agents", 2, 8);
  const auto trials = a.integer("--trials", 1, 100'000);
  const auto policy = a.text("--policy");
  const auto seed = a.integer("--seed", 0, std::numeric_limits<long long>::max() / 2);
  const auto out = a.text("--out");
  o.render = a.flag("--render");
  o.quiet = a.flag("--quiet");
  o.jobs = static_cast<int>(a.integer("--jobs", 1, 1, 64));
  c.deadlock_s = a.number("--deadlock-s", c.deadlock_s);
  c.sim.time_limit = a.number("--time-limit", 120.0);
  c.spec.iterations = static_cast<int>(a.integer("--iterations", c.spec.iterations, 10, 1'000'000));
  c.king.flee_radius = a.number("--flee-radius", c.king.flee_radius);
  c.king.push_distance = a.number("--push-distance", c.king.push_distance);
  c.king.scatter_step = a.number("--scatter-step", c.king.scatter_step);
  c.orca.time_horizon = a.number("--orca-tau", c.orca.time_horizon);
  c.orca.time_horizon_obst = a.number("--orca-tau-obst", c.orca.time_horizon_obst);
  c.orca.radius_margin = a.number("--orca-margin", c.orca.radius_margin);
  a.finish();
  if (!agents) throw CliError("missing required option --agents N");
  if (!trials) throw CliError("missing required option --trials N");
  if (!policy) throw CliError("missing required option --policy king|orca|none");
  if (!seed) throw CliError("missing required option --seed K");
  if (!out) throw CliError("missing required option --out DIR");
  auto p = sim::corridor::parsePolicy(*policy);
  if (!p) throw CliError("--policy: " + p.error().message);
  if (!(c.deadlock_s > 0.0)) throw CliError("--deadlock-s must be > 0 s");
  if (!(c.sim.time_limit > 0.0)) throw CliError("--time-limit must be > 0 s");
  if (auto ok = c.king.validate(); !ok) throw CliError(ok.error().message);
  if (auto ok = c.orca.validate(); !ok) throw CliError(ok.error().message);
  c.policy = *p;
  c.agents = static_cast<int>(*agents);
  c.sim.pedestrians = 0;
  o.trials = static_cast<int>(*trials);
  o.seed = static_cast<std::uint64_t>(*seed);
  o.out = *out;
  return o;
}

nlohmann::json trialJson(const sim::corridor::CorridorTrial& t) {
  nlohmann::json j = {{"seed", t.seed},
                      {"success", t.success},
                      {"deadlock", t.deadlock},
                      {"timeout", t.timeout},
                      {"time_s", t.time_s},
                      {"collisions", t.collisions},
                      {"robot_contacts", t.robot_contacts},
                      {"contact_steps", t.contact_steps},
                      {"wall_collisions", t.wall_collisions},
                      {"min_gap_m", t.min_gap_m},
                      {"longest_stall_s", t.longest_stall_s},
                      {"longest_no_arrival_s", t.longest_no_arrival_s},
                      {"reached", t.reached},
                      {"kings", t.kings},
                      {"pushes", t.pushes},
                      {"scatters", t.scatters},
                      {"standoffs", t.standoffs},
                      {"king_wait_steps", t.king_waits},
                      {"steps", t.steps},
                      {"wall_ms", t.wall_ms}};
  nlohmann::json log = nlohmann::json::array();
  for (const auto& c : t.contact_log) {
    log.push_back({{"t", c.t}, {"agents", {c.a, c.b}},
                   {"modes", {core::toString(c.mode_a), core::toString(c.mode_b)}},
                   {"parked", {c.parked_a, c.parked_b}}, {"gap_m", c.gap_m}});
  }
  j["contact_log"] = log;
  if (!t.error.empty()) j["error"] = t.error;
  return j;
}

nlohmann::json aggregate(const std::vector<sim::corridor::CorridorTrial>& ts) {
  const double n = static_cast<double>(ts.size());
  int ok = 0, dead = 0, timeout = 0, coll = 0, with_coll = 0, contacts = 0, walls = 0;
  double min_gap = std::numeric_limits<double>::infinity();
  double stall = 0.0, no_arrival = 0.0;
  std::vector<double> times;
  for (const auto& t : ts) {
    ok += t.success;
    dead += t.deadlock;
    timeout += t.timeout;
    coll += t.collisions;
    with_coll += t.collisions > 0;
    contacts += t.robot_contacts;
    walls += t.wall_collisions;
    min_gap = std::min(min_gap, t.min_gap_m);
    stall = std::max(stall, t.longest_stall_s);
    no_arrival = std::max(no_arrival, t.longest_no_arrival_s);
    if (t.success) times.push_back(t.time_s);
  }
  std::sort(times.begin(), times.end());
  nlohmann::json j = {{"trials", ts.size()},
                      {"success_rate", ok / n},
                      {"deadlock_rate", dead / n},
                      {"timeout_rate", timeout / n},
                      {"successes", ok},
                      {"deadlocks", dead},
                      {"timeouts", timeout},
                      {"collisions_total", coll},
                      {"trials_with_collisions", with_coll},
                      {"robot_contacts_total", contacts},
                      {"wall_collisions_total", walls},
                      {"min_gap_m", min_gap},
                      {"longest_stall_s", stall},
                      {"longest_no_arrival_s", no_arrival}};
  if (!times.empty()) {
    double sum = 0.0;
    for (double v : times) sum += v;
    j["time_s"] = {{"mean", sum / static_cast<double>(times.size())},
                   {"median", times[times.size() / 2]},
                   {"min", times.front()},
                   {"max", times.back()}};
  }
  return j;
}

nlohmann::json configJson(const Options& o) {
  const auto& c = o.cfg;
  return {{"policy", sim::corridor::toString(c.policy)},
          {"agents", c.agents},
          {"first_seed", o.seed},
          {"corridor", {{"width_m", c.spec.corridor_width}, {"length_m", c.spec.corridor_length},
                        {"room_depth_m", c.spec.room_depth}, {"room_height_m", c.spec.room_height},
                        {"jitter_m", c.spec.jitter}, {"iterations", c.spec.iterations},
                        {"step_m", c.spec.step}}},
          {"sim", {{"dt_s", c.sim.dt}, {"time_limit_s", c.sim.time_limit},
                   {"robot_radius_m", c.sim.robot_radius}, {"robot_speed_mps", c.sim.robot_speed},
                   {"sensor_range_m", c.sim.sensor_range}, {"pedestrians", c.sim.pedestrians},
                   {"strategy", planner::toString(c.sim.strategy)}, {"shared", c.sim.shared}}},
          {"deadlock", {{"no_progress_s", c.deadlock_s}, {"progress_eps_m", c.progress_eps}}},
          {"king", {{"flee_radius_m", c.king.flee_radius}, {"push_distance_m", c.king.push_distance},
                    {"scatter_step_m", c.king.scatter_step}, {"flee_step_m", c.king.flee_step},
                    {"contact_margin_m", c.king.contact_margin}, {"flee_margin_m", c.king.flee_margin},
                    {"standoff_radius_m", c.king.standoff_radius}, {"standoff_s", c.king.standoff_s}}},
          {"orca", {{"time_horizon_s", c.orca.time_horizon},
                    {"time_horizon_obst_s", c.orca.time_horizon_obst},
                    {"neighbor_dist_m", c.orca.neighbor_dist}, {"radius_margin_m", c.orca.radius_margin}}}};
}

void render(const Options& o, const sim::corridor::CorridorTrial& t) {
  const std::string policy = sim::corridor::toString(o.cfg.policy);
  const std::string base = (std::filesystem::path(o.out) / ("corridor_" + policy)).string();
  const std::string title = policy + " seed " + std::to_string(t.seed);
  if (auto r = sim::corridor::writeSnapshotFigure(t, o.cfg.sim.robot_radius, title,
                                                  base + "_snapshots.png");
      !r) {
    std::fprintf(stderr, "pecman-sim corridor: %s\n", r.error().message.c_str());
  }
  auto v = sim::corridor::writeAnimation(t, o.cfg.sim.robot_radius, title, base);
  if (!v) std::fprintf(stderr, "pecman-sim corridor: %s\n", v.error().message.c_str());
}

// Runs the trials, o.jobs at a time; trial i always has seed o.seed + i and
// lands at index i, so the output does not depend on the number of jobs.
std::vector<sim::corridor::CorridorTrial> runAll(const Options& o) {
  std::vector<sim::corridor::CorridorTrial> trials(static_cast<std::size_t>(o.trials));
  std::atomic<int> next{0};
  std::mutex print;
  std::string error;
  auto worker = [&] {
    for (int i = next++; i < o.trials; i = next++) {
      sim::corridor::TrialConfig c = o.cfg;
      c.seed = o.seed + static_cast<std::uint64_t>(i);
      c.record = o.render && i == 0;
      sim::corridor::CorridorTrial t = sim::corridor::runCorridorTrial(c, &core::steadyClock());
      if (c.record && t.error.empty()) render(o, t);
      t.frames.clear();
      std::lock_guard<std::mutex> lock(print);
      if (!t.error.empty() && error.empty()) error = t.error;
      if (!o.quiet) {
        std::printf("trial %d seed %llu: %s  t = %.2f s  collisions %d  kings %zu\n", i,
                    static_cast<unsigned long long>(t.seed),
                    t.success ? "ok" : (t.deadlock ? "DEADLOCK" : "timeout"), t.time_s,
                    t.collisions, t.kings.size());
        std::fflush(stdout);
      }
      trials[static_cast<std::size_t>(i)] = std::move(t);
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < std::min(o.jobs, o.trials); ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (!error.empty()) throw std::runtime_error(error);
  return trials;
}

}  // namespace

int cmdCorridor(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    }
  }
  Options o = parse(argc, argv);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw CliError("--out: cannot create directory " + o.out + ": " + ec.message());
  const std::vector<sim::corridor::CorridorTrial> trials = runAll(o);
  nlohmann::json j;
  j["config"] = configJson(o);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& t : trials) list.push_back(trialJson(t));
  j["trials"] = list;
  j["aggregate"] = aggregate(trials);
  const std::string path = (std::filesystem::path(o.out) / "summary.json").string();
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
  const auto& ag = j["aggregate"];
  std::printf("%s: %d trials, success %.1f %%, deadlock %.1f %%, timeouts %d, collisions %d -> %s\n",
              sim::corridor::toString(o.cfg.policy), o.trials,
              100.0 * ag["success_rate"].get<double>(), 100.0 * ag["deadlock_rate"].get<double>(),
              ag["timeouts"].get<int>(), ag["collisions_total"].get<int>(), path.c_str());
  return 0;
}

}  // namespace pecman::tools
