// TrialMonitor: a CorridorLayer that wraps the policy's layer (or none) and
// watches the trial: deadlock detection, robot-robot contacts, King events,
// and an optional per-step record for rendering.
//
// Deadlock: no active agent got closer to its goal (straight-line distance)
// by more than progress_eps below its best so far, and nobody arrived, for
// deadlock_s seconds.
// Contact: two discs overlapping (centre distance < sum of radii - 1e-9 m),
// parked agents included (they are still physically there); a contact is
// counted once when it starts.
#pragma once

#include <limits>
#include <vector>

#include "tools/sim/corridor/corridor_trial.hpp"
#include "tools/sim/corridor/king_layer.hpp"

namespace pecman::sim::corridor {

class TrialMonitor final : public CorridorLayer {
 public:
  /// `inner` (may be nullptr: every agent follows) and `king` (may be
  /// nullptr; the King layer if `inner` is one, for its reports) are not
  /// owned. Results accumulate into `out`.
  TrialMonitor(CorridorLayer* inner, const KingLayer* king, double deadlock_s, double progress_eps,
               bool record, CorridorTrial& out)
      : inner_(inner), king_(king), deadlock_s_(deadlock_s), eps_(progress_eps), record_(record),
        out_(out) {}

  void step(double t, double dt, std::span<const AgentView> agents, const core::WallMap& truth,
            std::span<core::CoordCommand> cmds) override;

  bool deadlocked() const { return deadlock_; }
  /// Time of the last progress [s].
  double lastProgress() const { return last_progress_; }

 private:
  void trackProgress(double t, std::span<const AgentView> agents);
  void trackContacts(double t, std::span<const AgentView> agents,
                     std::span<const core::CoordCommand> cmds);
  void record(double t, std::span<const AgentView> agents, std::span<const core::CoordCommand> cmds);

  CorridorLayer* inner_;
  const KingLayer* king_;
  double deadlock_s_;
  double eps_;
  bool record_;
  CorridorTrial& out_;
  std::vector<double> best_;
  std::vector<char> contact_;
  std::vector<core::CoordMode> prev_mode_;
  double last_progress_ = 0.0;
  double last_arrival_ = 0.0;
  int last_active_ = -1;
  double min_gap_ = std::numeric_limits<double>::infinity();
  bool deadlock_ = false;
};

}  // namespace pecman::sim::corridor
