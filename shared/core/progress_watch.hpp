// ProgressWatch: is a robot on its way to its goal, or stuck? Pure (time is
// passed in); one per robot; pecman-sim's agents and pecman-central's
// planner threads use the same rule.
//
// Progress is coming at least `approach_m` nearer the goal (straight line)
// than at the last progress, or moving `move_m` from where the robot was
// then (a detour, a flee, a back-off is progress too). No progress for
// `window_s` makes the robot stuck (one episode, reported once); the next
// progress ends the episode. Standing still for traffic counts: a robot
// held that long is what an operator wants to hear about (PECMAN's King
// layer holds robots for seconds, not half a minute).
#pragma once

#include <algorithm>

#include "shared/core/geometry.hpp"

namespace pecman::core {

struct ProgressParams {
  double window_s = 30.0;   ///< no progress this long: stuck [s]
  double approach_m = 0.5;  ///< nearer the goal by this is progress [m]
  double move_m = 2.0;      ///< moving this far is progress [m]
};

class ProgressWatch {
 public:
  /// kStuck: an episode began; kEnded: it ended (progress, a new goal, idle).
  enum class Event { kNone, kStuck, kEnded };

  explicit ProgressWatch(ProgressParams p = {}) : p_(p) {}

  /// A robot with a goal it has not reached, at `pos` at time `t` [s].
  Event update(double t, Vec2 pos, Vec2 goal) {
    const double remaining = dist(pos, goal);
    const bool fresh = !watching_ || dist(goal, ref_.goal) > 1e-9;  // first call, or a new goal
    if (fresh || remaining <= ref_.remaining - p_.approach_m || dist(pos, ref_.pos) >= p_.move_m) {
      const Event e = end(t);
      ref_ = Ref{t, pos, goal, remaining};
      watching_ = true;
      return e;
    }
    if (!stuck_ && t - ref_.t >= p_.window_s) {
      stuck_ = true;
      ++episodes_;
      return Event::kStuck;
    }
    return Event::kNone;
  }
  /// Arrived, no goal or no pose: nothing to watch (ends an episode).
  Event idle(double t) {
    const Event e = end(t);
    watching_ = false;
    return e;
  }

  bool stuck() const { return stuck_; }
  /// Time since the last progress [s] (0 when not watching).
  double sinceProgress(double t) const { return watching_ ? t - ref_.t : 0.0; }
  int episodes() const { return episodes_; }
  /// Total time in stuck episodes up to `t`, counted from each episode's
  /// last progress (the ongoing one included) [s].
  double stuckTime(double t) const { return stuck_time_ + (stuck_ ? t - ref_.t : 0.0); }
  /// The longest episode up to `t` [s].
  double longest(double t) const { return std::max(longest_, stuck_ ? t - ref_.t : 0.0); }
  /// The duration of the episode that ended last [s] (0 before any).
  double lastEpisode() const { return last_; }
  const ProgressParams& params() const { return p_; }

 private:
  struct Ref {
    double t = 0.0;
    Vec2 pos{0.0, 0.0};
    Vec2 goal{0.0, 0.0};
    double remaining = 0.0;
  };
  Event end(double t) {
    if (!stuck_) return Event::kNone;
    stuck_ = false;
    const double d = t - ref_.t;
    stuck_time_ += d;
    longest_ = std::max(longest_, d);
    last_ = d;
    return Event::kEnded;
  }

  ProgressParams p_;
  Ref ref_;
  bool watching_ = false;
  bool stuck_ = false;
  int episodes_ = 0;
  double stuck_time_ = 0.0;
  double longest_ = 0.0;
  double last_ = 0.0;
};

}  // namespace pecman::core
