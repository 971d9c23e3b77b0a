// pecman-sim run: one multi-agent trial.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/map_loader.hpp"
#include "shared/core/progress_watch.hpp"
#include "shared/core/walls_io.hpp"
#include "tools/sim/cli_args.hpp"
#include "tools/sim/commands.hpp"
#include "tools/sim/fault_options.hpp"
#include "tools/sim/render/render.hpp"
#include "tools/sim/result_json.hpp"
#include "tools/sim/world_options.hpp"

namespace pecman::tools {
namespace {

constexpr const char* kHelp = R"(usage: pecman-sim run (--scenario NAME | --map FILE.yaml | --walls FILE)
                     [--agents N] [--pedestrians M] [--strategy S] [--mode shared|independent]
                     --seed K --out DIR [--render] [--no-timing] [--time-limit S]
                     [--start X,Y/X,Y/...] [--goal X,Y/X,Y/...] [--iterations N]
                     [--drop-rate P] [--kill-planner [A@]T,...] [--restart [A@]T,...]
                     [--plan-timeout S] [--unknown-is-wall]
                     [--king on|off]

Runs one trial of the PECMAN loop and writes DIR/summary.json (with --render
also DIR/final.png and DIR/run.mp4). Scenarios: building, office, warehouse,
hospital, airport, campus, university (cross mode: agents start at corners
and go to the opposite corners). --map loads a ROS map_server map (YAML + PGM/PNG),
--walls the walls text format. Start/goal pairs are picked automatically
unless given: on a map in its known-free cells (not unknown, not occupied),
connected through them at the planner's clearance, every start and goal 2
robot radii + 0.5 m from every other; on walls anywhere clear of walls; a
map or walls file with no room for them is an error. Pedestrians walk only
on a map's known-free cells. Given points: one --start/--goal point per
agent (their number is the agent count, --agents must agree; no two closer
than two robot radii). --unknown-is-wall traces the map's unknown cells as
walls too (the walls are then the outline of its free space).
--king off disables Phase 4 (Global King corridor coordination, on by default as in the paper's trials). --no-timing writes the clock-measured values as 0 so
that the summary is bit-identical for the same inputs.
Exit status: 0 all agents reached their goals, 1 some did not, 2 bad input.
)";

}  // namespace

int cmdRun(int argc, char** argv) {
  CliArgs a(argc, argv, 2);
  if (a.flag("--help")) {
    std::fputs(kHelp, stdout);
    std::fputs(kFaultOptionsHelp, stdout);
    return 0;
  }
  WorldOptions w = parseWorldOptions(a);
  const std::string out = a.requiredText("--out");
  const bool render = a.flag("--render");
  const bool timing = !a.flag("--no-timing");
  w.config.faults = parseFaultOptions(a, w.agents);
  a.finish();
  sim::Scenario scenario = buildScenario(w);
  if (w.config.faults.any()) std::printf("faults: %s\n", describeFaults(w.config.faults).c_str());
  std::filesystem::create_directories(out);

  sim::Simulation simulation(std::move(scenario), w.config, timing ? &core::steadyClock() : nullptr);
  const std::unique_ptr<sim::CorridorLayer> layer = makeCorridorLayer(w);
  simulation.setCorridorLayer(layer.get());
  sim::Animation anim;
  sim::RenderOptions ropt;
  ropt.title = simulation.scenario().name + "  " + planner::toString(w.config.strategy) + "  " +
               (w.config.shared ? "shared" : "independent");
  const int every = std::max(1, static_cast<int>(0.2 / w.config.dt));  // a frame per 0.2 s
  if (render) {
    if (auto r = anim.open(out + "/run.mp4", simulation, 20.0, ropt); !r) {
      std::fprintf(stderr, "pecman-sim run: %s\n", r.error().message.c_str());
      return 1;
    }
  }
  int step = 0;
  while (simulation.step()) {
    if (render && ++step % every == 0) anim.add(simulation);
  }
  const sim::TrialResult r = simulation.result();
  if (render) {
    anim.add(simulation);
    if (auto c = anim.close(); !c) std::fprintf(stderr, "pecman-sim run: %s\n", c.error().message.c_str());
    if (auto p = sim::writeFramePng(simulation, out + "/final.png", ropt); !p) {
      std::fprintf(stderr, "pecman-sim run: %s\n", p.error().message.c_str());
    }
  }
  nlohmann::json summary = sim::toJson(r, timing);
  const sim::Scenario& sc = simulation.scenario();
  for (std::size_t i = 0; i < summary["agents"].size() && i < sc.starts.size(); ++i) {
    summary["agents"][i]["start"] = {sc.starts[i].x(), sc.starts[i].y()};
    summary["agents"][i]["goal"] = {sc.goals[i].x(), sc.goals[i].y()};
  }
  std::ofstream f(out + "/summary.json");
  f << summary.dump(2) << "\n";
  if (!f) {
    std::fprintf(stderr, "pecman-sim run: cannot write %s/summary.json\n", out.c_str());
    return 1;
  }
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const sim::AgentResult& ar = r.agents[i];
    if (ar.stuck_episodes > 0) {
      std::printf("agent %zu: stuck %d time(s), %.1f s in all (no progress towards its goal for %.0f s)%s\n", i,
                  ar.stuck_episodes, ar.stuck_s, core::ProgressParams{}.window_s, ar.reached ? "; arrived" : "");
    }
  }
  std::printf("%s: %s in %.1f s (team), rebuilds %d, replans %d, wall collisions %d, stuck agents %d -> %s/\n",
              r.scenario.c_str(), r.success ? "all agents reached their goals" : "NOT all agents arrived",
              r.team_time_s, r.rebuilds, r.replans, r.collisions, r.stuck_agents, out.c_str());
  return r.success ? 0 : 1;
}

}  // namespace pecman::tools
