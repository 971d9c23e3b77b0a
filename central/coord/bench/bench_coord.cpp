// pecman-bench-coord: cost of one Coordinator::step (the layer runs every
// 50 ms on the coordinator thread). A 24 x 10 m two-room map with a 2 m x 8 m
// corridor and N agents (2..8) on paths through it, placed so that push,
// flee (corridor retreat) and hold all happen.
#include <benchmark/benchmark.h>

#include <vector>

#include "central/coord/coordinator.hpp"

namespace {

using pecman::core::Vec2;

struct Scene {
  explicit Scene(int n) : walls(pecman::core::Box{Vec2(0, 0), Vec2(24, 10)}, 0.5) {
    const std::vector<pecman::core::Segment> segs = {
        {Vec2(0, 0), Vec2(24, 0)},  {Vec2(24, 0), Vec2(24, 10)}, {Vec2(24, 10), Vec2(0, 10)},
        {Vec2(0, 10), Vec2(0, 0)},  {Vec2(8, 0), Vec2(8, 4)},    {Vec2(8, 6), Vec2(8, 10)},
        {Vec2(16, 0), Vec2(16, 4)}, {Vec2(16, 6), Vec2(16, 10)}, {Vec2(8, 4), Vec2(16, 4)},
        {Vec2(8, 6), Vec2(16, 6)}};
    for (const auto& s : segs) (void)walls.addWall(s);
    // The King (0) in the corridor heading right; 1 touching ahead of it
    // (pushed), 2 further down the corridor (retreats), 3 behind it (holds),
    // the rest in the right room (flee or follow).
    const Vec2 pos[] = {Vec2(10, 5),   Vec2(11.05, 5), Vec2(13.5, 5), Vec2(6.8, 3.5),
                        Vec2(17.5, 5), Vec2(18, 7.5),  Vec2(19, 2.5), Vec2(20.5, 5)};
    for (int i = 0; i < n && i < 8; ++i) {
      pecman::coord::AgentState a;
      a.id = i;
      a.pos = pos[i];
      const bool rightwards = i == 0 || i == 3;
      a.goal = rightwards ? Vec2(21.5, 5) : Vec2(2.5, 5);
      a.criticality = i == 0 ? 1.0 : 0.0;
      agents.push_back(a);
      const Vec2 mouth_in = rightwards ? Vec2(8.5, 5) : Vec2(15.5, 5);
      const Vec2 mouth_out = rightwards ? Vec2(15.5, 5) : Vec2(8.5, 5);
      if (i <= 2) {
        paths.push_back({a.pos, mouth_out, a.goal});
      } else {
        paths.push_back({a.pos, mouth_in, mouth_out, a.goal});
      }
    }
    for (std::size_t i = 0; i < agents.size(); ++i) agents[i].path = paths[i];
    out.resize(agents.size());
  }
  pecman::core::WallMap walls;
  std::vector<pecman::coord::AgentState> agents;
  std::vector<std::vector<Vec2>> paths;
  std::vector<pecman::core::CoordCommand> out;
};

void BM_CoordinatorStep(benchmark::State& state) {
  Scene s(static_cast<int>(state.range(0)));
  auto c = pecman::coord::Coordinator::create(pecman::coord::Params{});
  pecman::coord::Input in;
  in.agents = s.agents;
  in.walls = &s.walls;
  pecman::coord::StepReport last;
  for (auto _ : state) {
    auto r = c->step(in, s.out);
    benchmark::DoNotOptimize(r);
    if (r) last = *r;
  }
  // What the step did (so the timing is of real work, not an early exit).
  state.counters["fleeing"] = last.fleeing;
  state.counters["holding"] = last.holding;
  state.counters["pushed"] = last.pushed;
}
BENCHMARK(BM_CoordinatorStep)->Arg(2)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
