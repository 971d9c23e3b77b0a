#include "central/fleet/fleet_ingest.hpp"

#include <algorithm>
#include <string>

#include "shared/core/clock.hpp"

namespace pecman::fleet {

FleetIngest::FleetIngest(const FleetConfig& config, DeltaLog& log)
    : config_(config), log_(log), fleet_(config.bounds, config.wall_cell) {
  robots_.reserve(config.robots.size());
  for (const RobotConfig& r : config.robots) {
    mapping::IngestParams p;
    p.extract = config.ingest.extract;
    p.extract.transform = r.transform;
    robots_.emplace_back(p);
  }
  // The fleet-level coverage test uses the same tolerance rule as WallIngest's
  // default (twice the extraction tolerance; 1.5 cells is resolved per grid,
  // so take 0.1 m when the tolerance is "auto").
  const double tol = config.ingest.extract.tolerance > 0.0 ? 2.0 * config.ingest.extract.tolerance : 0.1;
  diff_ = mapping::DiffParams::withTolerance(tol);
}

core::Result<IngestReport> FleetIngest::ingest(int robot, const core::OccupancyGrid& grid) {
  if (robot < 0 || static_cast<std::size_t>(robot) >= robots_.size()) {
    return core::makeError("ingest: unknown robot index " + std::to_string(robot));
  }
  core::Stopwatch sw(&core::steadyClock());
  auto fresh = robots_[static_cast<std::size_t>(robot)].ingest(grid);
  if (!fresh) return core::makeError(config_.robots[static_cast<std::size_t>(robot)].name + "/map: " + fresh.error().message);
  IngestReport rep;
  rep.extracted_new = fresh->size();
  std::vector<core::Segment> clipped;
  clipped.reserve(fresh->size());
  for (const auto& s : *fresh) {
    if (auto c = core::clipToBox(s, config_.bounds)) clipped.push_back(*c);
  }
  std::vector<core::Segment> delta;
  std::size_t fleet_new = 0;
  if (config_.mode == MapMode::kShared) {
    delta = mapping::diffWalls(fleet_, clipped, diff_);
    fleet_new = delta.size();
  } else {
    // Robot i's planner needs all its new walls; the fleet map (and the
    // coordinator) only those no robot contributed yet: those go first.
    delta = std::move(clipped);
    auto known = [&](const core::Segment& s) { return mapping::diffWalls(fleet_, {&s, 1}, diff_).empty(); };
    fleet_new = static_cast<std::size_t>(
        std::stable_partition(delta.begin(), delta.end(), [&](const core::Segment& s) { return !known(s); }) -
        delta.begin());
  }
  if (!delta.empty()) {
    for (std::size_t k = 0; k < fleet_new; ++k) (void)fleet_.addWall(delta[k]);  // clipped: inside the bounds
    rep.appended = delta.size();
    rep.fleet_new = fleet_new;
    rep.seq = log_.append(robot, std::move(delta), fleet_new);
  }
  rep.micros = sw.elapsedMicros();
  return rep;
}

}  // namespace pecman::fleet
