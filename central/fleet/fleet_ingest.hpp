// FleetIngest: robot occupancy grids -> wall deltas in the shared planning
// frame -> the DeltaLog (PECMAN "Map alignment" + Phase 2 on the server).
//
// Per grid of robot i: extract walls with mapping::WallIngest (robot i's own
// instance: SLAM maps are whole, growing maps, so it remembers what it
// returned) through T_i into the planning frame; then
//   shared mode:      diff those against every wall any robot contributed
//                     (a wall two robots see is sent once) and append
//                     one delta (source i) that every planner applies;
//   independent mode: append robot i's new walls as is; only robot i's
//                     planner applies them (readers filter by source).
// Walls are clipped to the planning bounds (the planners' maps); pieces
// outside are dropped. Empty deltas are not appended.
// Thread safety: none; the ingest thread owns it (it is the log's writer).
#pragma once

#include <cstdint>
#include <vector>

#include "central/fleet/config.hpp"
#include "central/fleet/delta_log.hpp"
#include "central/mapping/wall_ingest.hpp"
#include "shared/core/sensor_types.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::fleet {

struct IngestReport {
  std::size_t extracted_new = 0;  ///< new walls of this robot's map (its own diff)
  std::size_t appended = 0;       ///< walls in the appended delta (0: nothing appended)
  std::size_t fleet_new = 0;      ///< of those, new to the fleet (shared mode: all)
  std::uint64_t seq = 0;          ///< the delta's seq if appended
  double micros = 0.0;
};

class FleetIngest {
 public:
  FleetIngest(const FleetConfig& config, DeltaLog& log);

  /// Ingests robot `robot`'s latest grid (in its SLAM frame). Errors: an
  /// unknown robot index, the extraction's errors (bad grid). The log never
  /// refuses a delta (a full log evicts its laggards, DeltaLog).
  core::Result<IngestReport> ingest(int robot, const core::OccupancyGrid& grid);

  /// The fleet's known walls: every wall new to the fleet, once.
  const core::WallMap& fleetWalls() const { return fleet_; }

 private:
  const FleetConfig& config_;
  DeltaLog& log_;
  std::vector<mapping::WallIngest> robots_;
  core::WallMap fleet_;
  mapping::DiffParams diff_;
};

}  // namespace pecman::fleet
