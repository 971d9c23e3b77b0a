// KingLayer: sim::CorridorLayer adapter around the Global King coordinator
// (central/coord). Converts AgentViews into coord::AgentState (task
// criticality 0, battery 1, health 1 unless set with setPrioritySources) and
// uses the true map to keep pushes, scatters and flees out of walls.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "central/coord/coordinator.hpp"
#include "tools/sim/corridor_layer.hpp"

namespace pecman::sim::corridor {

class KingLayer final : public CorridorLayer {
 public:
  /// Fails (naming the field) if the parameters are invalid.
  static core::Result<std::unique_ptr<KingLayer>> create(const coord::Params& params);

  void step(double t, double dt, std::span<const AgentView> agents, const core::WallMap& truth,
            std::span<core::CoordCommand> out) override;

  /// Per-agent priority sources by agent index (missing entries: defaults).
  void setPrioritySources(std::vector<double> criticality, std::vector<double> battery,
                          std::vector<double> health);
  const coord::StepReport& lastReport() const { return report_; }
  /// The first input error the coordinator reported (then every agent was
  /// told to hold), empty if none.
  const std::string& error() const { return error_; }

 private:
  explicit KingLayer(coord::Coordinator c) : coord_(std::move(c)) {}

  coord::Coordinator coord_;
  coord::StepReport report_;
  std::string error_;
  std::vector<coord::AgentState> states_;
  std::vector<double> criticality_, battery_, health_;
};

}  // namespace pecman::sim::corridor
