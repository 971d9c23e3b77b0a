#include "central/fleet/fleet_ingest.hpp"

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
  std::vector<core::Segment> delta =
      config_.mode == MapMode::kShared ? mapping::diffWalls(fleet_, clipped, diff_) : std::move(clipped);
  if (!delta.empty()) {
    for (const auto& s : delta) (void)fleet_.addWall(s);  // clipped: inside the bounds
    rep.appended = delta.size();
    auto seq = log_.append(robot, std::move(delta));
    if (!seq) return seq.error();
    rep.seq = *seq;
  }
  rep.micros = sw.elapsedMicros();
  return rep;
}

}  // namespace pecman::fleet
