#include "tools/sim/corridor/corridor_monitor.hpp"

#include <algorithm>

namespace pecman::sim::corridor {

void TrialMonitor::step(double t, double dt, std::span<const AgentView> agents,
                        const core::WallMap& truth, std::span<core::CoordCommand> cmds) {
  if (inner_) {
    inner_->step(t, dt, agents, truth, cmds);
  } else {
    for (auto& c : cmds) c = core::CoordCommand{};
  }
  const std::size_t n = agents.size();
  if (best_.size() != n) {
    best_.assign(n, std::numeric_limits<double>::infinity());
    contact_.assign(n * n, 0);
    prev_mode_.assign(n, core::CoordMode::kFollow);
  }
  trackProgress(t, agents);
  trackContacts(t, agents, cmds);
  if (king_) {
    const coord::StepReport& r = king_->lastReport();
    if (r.crowned && r.king >= 0) out_.kings.push_back(r.king);
    out_.pushes += r.pushed;
    out_.scatters += r.scattered;
    out_.standoffs += r.standoffs;
    out_.king_waits += r.king_waits ? 1 : 0;
    out_.flee_steps += r.fleeing;
    if (!king_->error().empty() && out_.error.empty()) out_.error = king_->error();
  }
  if (record_) record(t, agents, cmds);
}

void TrialMonitor::trackProgress(double t, std::span<const AgentView> agents) {
  int active = 0;
  bool progress = false;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (!agents[i].active) continue;
    ++active;
    const double d = core::dist(agents[i].pos, agents[i].goal);
    if (d < best_[i] - eps_) {
      best_[i] = d;
      progress = true;
    }
  }
  if (active != last_active_) {
    progress = true;  // someone arrived (or the first step)
    last_arrival_ = t;
  }
  last_active_ = active;
  if (progress) last_progress_ = t;
  if (active > 0) {
    out_.longest_stall_s = std::max(out_.longest_stall_s, t - last_progress_);
    out_.longest_no_arrival_s = std::max(out_.longest_no_arrival_s, t - last_arrival_);
  }
  if (active > 0 && t - last_progress_ >= deadlock_s_ - 1e-9) deadlock_ = true;
}

void TrialMonitor::trackContacts(double t, std::span<const AgentView> agents,
                                 std::span<const core::CoordCommand> cmds) {
  const std::size_t n = agents.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double gap = core::dist(agents[i].pos, agents[j].pos) - agents[i].radius - agents[j].radius;
      min_gap_ = std::min(min_gap_, gap);
      const bool touch = gap < -1e-9;
      char& was = contact_[i * n + j];
      if (touch) ++out_.contact_steps;
      if (touch && !was) {
        ++out_.robot_contacts;
        if (out_.contact_log.size() < CorridorTrial::kMaxContactLog) {
          out_.contact_log.push_back(Contact{t, static_cast<int>(i), static_cast<int>(j),
                                             prev_mode_[i], prev_mode_[j], !agents[i].active,
                                             !agents[j].active, gap});
        }
      }
      was = touch ? 1 : 0;
    }
  }
  out_.min_gap_m = min_gap_;
  // The positions seen now result from the previous step's commands.
  for (std::size_t i = 0; i < n && i < cmds.size(); ++i) prev_mode_[i] = cmds[i].mode;
}

void TrialMonitor::record(double t, std::span<const AgentView> agents,
                          std::span<const core::CoordCommand> cmds) {
  Frame f;
  f.t = t;
  f.king = cmds.empty() ? -1 : cmds[0].king;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    f.pos.push_back(agents[i].pos);
    f.active.push_back(agents[i].active ? 1 : 0);
    f.mode.push_back(cmds[i].mode);
    f.target.push_back(cmds[i].target);
  }
  out_.frames.push_back(std::move(f));
}

}  // namespace pecman::sim::corridor
