// The peer: OMPL's RRTstar and RRT (Debian libompl-dev 1.5.2) on the same
// walls, clearance and vertex counts as BM_Build, in the same binary.
#include <benchmark/benchmark.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "tools/bench/bench_maps.hpp"

namespace pecman::bench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Expose the vertex count so the run can stop at exactly N vertices.
class CountingRRTstar : public og::RRTstar {
 public:
  using og::RRTstar::RRTstar;
  std::size_t vertices() const { return nn_ ? nn_->size() : 0; }
};
class CountingRRT : public og::RRT {
 public:
  using og::RRT::RRT;
  std::size_t vertices() const { return nn_ ? nn_->size() : 0; }
};

struct Problem {
  core::WallMap map = building41();
  double clearance = 0.3;
  double range = 1.0;
  double motion_check = 0.05;  // [m]
};

template <class PlannerT>
void runOmpl(benchmark::State& state, bool reachable_goal) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto target = static_cast<std::size_t>(state.range(0));
  Problem pb;
  double cost_sum = 0.0;
  std::size_t solved = 0;
  // OMPL takes one seed per process, before its first random number.
  static const bool seeded = [] {
    ompl::RNG::setSeed(1);
    return true;
  }();
  (void)seeded;
  for (auto _ : state) {
    state.PauseTiming();
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(32.0);
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    const core::WallMap& map = pb.map;
    const double clearance = pb.clearance;
    ss.setStateValidityChecker([&map, clearance](const ob::State* s) {
      const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
      return map.pointClear(core::Vec2(v->values[0], v->values[1]), clearance);
    });
    ss.getSpaceInformation()->setStateValidityCheckingResolution(pb.motion_check / 32.0);
    ob::ScopedState<> start(space), goal(space);
    start[0] = 2.0;
    start[1] = 2.0;
    // RRT stops at its first solution: give it an unreachable goal (a point
    // on a wall, zero tolerance) so it grows to the same vertex count.
    goal[0] = reachable_goal ? 30.0 : 14.0;
    goal[1] = reachable_goal ? 30.0 : 14.0;
    ss.setStartAndGoalStates(start, goal, reachable_goal ? 0.5 : 1e-9);
    ss.getProblemDefinition()->setOptimizationObjective(
        std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation()));
    auto planner = std::make_shared<PlannerT>(ss.getSpaceInformation());
    planner->setRange(pb.range);
    ss.setPlanner(planner);
    ss.setup();
    PlannerT* raw = planner.get();
    const ob::PlannerTerminationCondition until_n(
        [raw, target] { return raw->vertices() >= target; });
    state.ResumeTiming();
    const ob::PlannerStatus st = ss.solve(until_n);
    state.PauseTiming();
    if (st == ob::PlannerStatus::EXACT_SOLUTION) {
      ++solved;
      cost_sum += ss.getSolutionPath().length();
    }
    state.ResumeTiming();
  }
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
  if (solved) state.counters["path_cost"] = cost_sum / static_cast<double>(solved);
}

void BM_OmplRRTstar(benchmark::State& state) { runOmpl<CountingRRTstar>(state, true); }
void BM_OmplRRT(benchmark::State& state) { runOmpl<CountingRRT>(state, false); }

BENCHMARK(BM_OmplRRTstar)->Arg(5000)->Arg(15000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_OmplRRT)->Arg(5000)->Arg(15000)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace pecman::bench
