// pecman-sim plan: grow a tree on a walls file and print the path.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "central/planner/planner.hpp"
#include "shared/core/walls_io.hpp"
#include "tools/sim/cli_args.hpp"
#include "tools/sim/commands.hpp"
#include "tools/sim/simulation.hpp"

namespace pecman::tools {
namespace {

constexpr const char* kHelp = R"(usage: pecman-sim plan --walls FILE --start X,Y --goal X,Y
                      (--iterations N | --nodes N) [--clearance R] [--step S]
                      --seed S [--json]

Grows a goal-rooted RRT* tree on the walls and prints build time, node count,
iterations, path cost and the path from start to goal. --clearance is the
distance edges keep from walls (default 0.55 m: robot radius 0.5 m plus the
0.05 m planning margin, the clearance `pecman-sim run` plans and checks
reachability with), --step the RRT* steering step (default 1 m).
Exit status: 0 path found, 3 no path, 2 bad input.
)";

void checkPoint(const char* what, const core::Vec2& p, const core::WallMap& map, double clearance,
                const std::string& file) {
  if (!map.bounds().contains(p)) {
    throw CliError(std::string(what) + " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                   ") lies outside the map bounds of " + file);
  }
  if (!map.pointClear(p, clearance)) {
    throw CliError(std::string(what) + " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                   ") lies inside a wall of " + file + " (closer than the clearance " +
                   std::to_string(clearance) + " m)");
  }
}

}  // namespace

int cmdPlan(int argc, char** argv) {
  CliArgs a(argc, argv, 2);
  if (a.flag("--help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const std::string file = a.requiredText("--walls");
  const auto start = a.point("--start");
  const auto goal = a.point("--goal");
  const auto iterations = a.integer("--iterations", 1, 50'000'000);
  const auto nodes = a.integer("--nodes", 1, 50'000'000);
  planner::Params params;
  params.clearance = a.number("--clearance", sim::SimConfig{}.plannerClearance());
  params.step = a.number("--step", params.step);
  const auto seed = a.integer("--seed", 0, std::numeric_limits<long long>::max());
  const bool json = a.flag("--json");
  a.finish();
  if (!start) throw CliError("missing required option --start X,Y");
  if (!goal) throw CliError("missing required option --goal X,Y");
  if (!seed) throw CliError("missing required option --seed S");
  if (iterations.has_value() == nodes.has_value()) {
    throw CliError("give exactly one of --iterations N or --nodes N");
  }
  params.iterations = iterations ? static_cast<int>(*iterations) : 1;
  if (auto v = params.validate(); !v) throw CliError(v.error().message);

  auto map = core::loadWallsFile(file);
  if (!map) throw CliError(map.error().message);
  checkPoint("start", *start, *map, params.clearance, file);
  checkPoint("goal", *goal, *map, params.clearance, file);

  core::Rng rng(static_cast<std::uint64_t>(*seed));
  const auto t0 = std::chrono::steady_clock::now();
  planner::Planner planner(params, std::move(*map), *goal, rng);
  int total_iterations = params.iterations;
  if (nodes) {
    const auto g = planner.growToNodes(static_cast<std::size_t>(*nodes),
                                       static_cast<int>(std::min<long long>(*nodes * 50, 2e9)));
    total_iterations += g.iterations;
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  planner.onObstacles({}, *start, 0.0);
  const planner::Path& path = planner.currentPath();
  const bool success = path.ok();

  if (json) {
    nlohmann::json j;
    j["build_ms"] = build_ms;
    j["nodes"] = planner.tree().liveCount();
    j["iterations"] = total_iterations;
    j["success"] = success;
    j["path_cost"] = success ? nlohmann::json(path.cost) : nlohmann::json(nullptr);
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : path.points) pts.push_back({p.x(), p.y()});
    j["path"] = pts;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("build_ms: %.3f\nnodes: %zu\niterations: %d\n", build_ms,
                planner.tree().liveCount(), total_iterations);
    if (success) {
      std::printf("path_cost: %.4f\npath:", path.cost);
      for (const auto& p : path.points) std::printf(" %.3f,%.3f", p.x(), p.y());
      std::printf("\n");
    }
  }
  if (!success) {
    std::fprintf(stderr,
                 "pecman-sim plan: no path from the start to the goal in %s with clearance %g m "
                 "(unreachable, or the tree is too sparse: try more --nodes)\n",
                 file.c_str(), params.clearance);
    return 3;
  }
  return 0;
}

}  // namespace pecman::tools
