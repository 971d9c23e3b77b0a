// pecman-sim smart-bench: the single-robot SMART benchmark.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "tools/sim/cli_args.hpp"
#include "tools/sim/commands.hpp"
#include "tools/sim/smart_bench.hpp"

namespace pecman::tools {
namespace {
constexpr const char* kHelp = R"(usage: pecman-sim smart-bench --obstacle-speed V --trials N --seed S [--json]
                             [--iterations N] [--step S] [--robot-speed V] [--dt S]

The single-robot SMART benchmark: 32 x 32 m room, start (2, 2), goal (30, 30),
15 discs (r = 1 m) on random waypoints at V m/s, a point robot at 4 m/s.
Reports success rate, collisions and the mean/median/p99 replanning time.
)";
}  // namespace

int cmdSmartBench(int argc, char** argv) {
  CliArgs a(argc, argv, 2);
  if (a.flag("--help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  sim::SmartBenchConfig cfg;
  const auto speed = a.number("--obstacle-speed");
  const auto trials = a.integer("--trials", 1, 1'000'000);
  const auto seed = a.integer("--seed", 0, std::numeric_limits<long long>::max());
  cfg.iterations = static_cast<int>(a.integer("--iterations", cfg.iterations, 10, 10'000'000));
  cfg.step = a.number("--step", cfg.step);
  cfg.robot_speed = a.number("--robot-speed", cfg.robot_speed);
  cfg.dt = a.number("--dt", cfg.dt);
  const bool json = a.flag("--json");
  a.finish();
  if (!speed) throw CliError("missing required option --obstacle-speed V");
  if (!trials) throw CliError("missing required option --trials N");
  if (!seed) throw CliError("missing required option --seed S");
  cfg.obstacle_speed = *speed;
  cfg.trials = static_cast<int>(*trials);
  cfg.seed = static_cast<std::uint64_t>(*seed);
  if (auto valid = cfg.validate(); !valid) {  // "robot_speed must ..." -> "--robot-speed must ..."
    std::string m = valid.error().message;
    for (std::size_t i = 0; i < m.size() && m[i] != ' '; ++i) {
      if (m[i] == '_') m[i] = '-';
    }
    throw CliError("--" + m);
  }

  const sim::SmartBenchResult r = sim::runSmartBench(cfg, &core::steadyClock());
  if (json) {
    nlohmann::json j;
    j["obstacle_speed"] = cfg.obstacle_speed;
    j["trials"] = cfg.trials;
    j["success_rate"] = r.success_rate;
    j["collisions"] = r.collisions;
    j["timeouts"] = r.timeouts;
    j["replans"] = r.replan_us.size();
    j["replan_ms"] = {{"mean", r.replan_ms_mean}, {"median", r.replan_ms_median},
                      {"p99", r.replan_ms_p99}};
    nlohmann::json list = nlohmann::json::array();
    for (const auto& t : r.trials) {
      list.push_back({{"seed", t.seed}, {"success", t.success}, {"collision", t.collision},
                      {"timeout", t.timeout}, {"time_s", t.time_s},
                      {"path_length", t.path_length}, {"replans", t.replans}});
    }
    j["trial_results"] = list;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("obstacle speed %.2f m/s, %d trials\n", cfg.obstacle_speed, cfg.trials);
    std::printf("success rate: %.1f %%  collisions: %d  timeouts: %d\n", 100.0 * r.success_rate,
                r.collisions, r.timeouts);
    std::printf("replans: %zu  replanning time mean %.3f ms, median %.3f ms, p99 %.3f ms\n",
                r.replan_us.size(), r.replan_ms_mean, r.replan_ms_median, r.replan_ms_p99);
  }
  return 0;
}

}  // namespace pecman::tools
