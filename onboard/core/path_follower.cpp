#include "onboard/core/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pecman::onboard {

using core::Vec2;

core::Result<void> FollowerParams::validate() const {
  struct Field {
    const char* name;
    double value;
    bool ok;
    const char* expected;
  };
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto nonneg = [](double x) { return std::isfinite(x) && x >= 0.0; };
  const Field fields[] = {
      {"desired_speed", desired_speed, pos(desired_speed), "> 0 [m/s]"},
      {"lookahead_time", lookahead_time, nonneg(lookahead_time), ">= 0 [s]"},
      {"min_lookahead", min_lookahead, pos(min_lookahead), "> 0 [m]"},
      {"max_lookahead", max_lookahead, pos(max_lookahead) && max_lookahead >= min_lookahead,
       ">= min_lookahead [m]"},
      {"regulated_min_radius", regulated_min_radius, nonneg(regulated_min_radius), ">= 0 [m]"},
      {"regulated_min_speed", regulated_min_speed, nonneg(regulated_min_speed), ">= 0 [m/s]"},
      {"approach_distance", approach_distance, nonneg(approach_distance), ">= 0 [m]"},
      {"min_approach_speed", min_approach_speed, pos(min_approach_speed), "> 0 [m/s]"},
      {"goal_tolerance", goal_tolerance, pos(goal_tolerance), "> 0 [m]"},
      {"max_w", max_w, pos(max_w), "> 0 [rad/s]"},
      {"rotate_min_angle", rotate_min_angle,
       pos(rotate_min_angle) && rotate_min_angle <= M_PI, "in (0, pi] [rad]"},
      {"rotate_speed", rotate_speed, pos(rotate_speed), "> 0 [rad/s]"},
      {"max_reverse_distance", max_reverse_distance, nonneg(max_reverse_distance), ">= 0 [m]"},
      {"search_distance", search_distance, pos(search_distance), "> 0 [m]"},
      {"path_capacity", static_cast<double>(path_capacity),
       path_capacity >= 2 && path_capacity <= (1u << 20), "in [2, 1048576]"},
  };
  for (const Field& f : fields) {
    if (!f.ok) {
      return core::makeError(std::string("follower.") + f.name + " = " + std::to_string(f.value) +
                             ": expected " + f.expected);
    }
  }
  return {};
}

const char* toString(FollowStatus s) {
  switch (s) {
    case FollowStatus::kNoPath: return "no-path";
    case FollowStatus::kFollowing: return "following";
    case FollowStatus::kRotating: return "rotating";
    case FollowStatus::kGoalReached: return "goal-reached";
    case FollowStatus::kHolding: return "holding";
  }
  return "unknown";
}

PathFollower::PathFollower(const FollowerParams& p)
    : p_(p), pts_(std::max<std::uint32_t>(p.path_capacity, 2)),
      arc_(std::max<std::uint32_t>(p.path_capacity, 2)) {}

void PathFollower::clearPath() {
  size_ = 0;
  progress_ = 0;
  goal_reached_ = false;
}

core::Result<void> PathFollower::setPath(std::span<const Vec2> points) {
  clearPath();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& q = points[i];
    if (!core::isFinite(q)) {
      clearPath();
      return core::makeError("path point " + std::to_string(i) + " is not finite");
    }
    if (size_ > 0 && q == pts_[size_ - 1]) continue;
    if (size_ == pts_.size()) {
      clearPath();
      return core::makeError("path has " + std::to_string(points.size()) +
                             " points, more than follower.path_capacity = " +
                             std::to_string(pts_.size()));
    }
    arc_[size_] = size_ == 0 ? 0.0 : arc_[size_ - 1] + core::dist(pts_[size_ - 1], q);
    pts_[size_++] = q;
  }
  return {};
}

std::size_t PathFollower::closestSegment(const Vec2& p) const {
  std::size_t best = progress_;
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t i = progress_;
  for (; i + 1 < size_; ++i) {
    // Past the window, go on only while the distance keeps falling.
    if (arc_[i] - arc_[progress_] > p_.search_distance && best + 1 < i) break;
    const double d2 = core::pointSegmentDistance2(p, core::Segment{pts_[i], pts_[i + 1]});
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  // Far from the path inside the window (the pose jumped, e.g. a SLAM
  // correction): search the rest of the path once.
  if (best_d2 > p_.max_lookahead * p_.max_lookahead) {
    for (; i + 1 < size_; ++i) {
      const double d2 = core::pointSegmentDistance2(p, core::Segment{pts_[i], pts_[i + 1]});
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
  }
  return best;
}

Vec2 PathFollower::pointAt(double s) const {
  const double total = arc_[size_ - 1];
  s = std::clamp(s, 0.0, total);
  const auto it = std::upper_bound(arc_.begin(), arc_.begin() + static_cast<long>(size_), s);
  std::size_t j = static_cast<std::size_t>(it - arc_.begin());  // first point beyond s
  if (j >= size_) return pts_[size_ - 1];
  if (j == 0) return pts_[0];
  const double len = arc_[j] - arc_[j - 1];
  const double t = len > 0.0 ? (s - arc_[j - 1]) / len : 0.0;
  return pts_[j - 1] + t * (pts_[j] - pts_[j - 1]);
}

FollowOutput PathFollower::step(const core::Pose2& pose, double current_v,
                                const core::CoordCommand& cmd) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) {
    return FollowOutput{};
  }
  const double v_abs = std::isfinite(current_v) ? std::abs(current_v) : 0.0;
  const double lookahead =
      std::clamp(v_abs * p_.lookahead_time, p_.min_lookahead, p_.max_lookahead);
  const double cap = cmd.max_speed > 0.0 ? std::min(cmd.max_speed, p_.desired_speed)
                                         : p_.desired_speed;
  FollowOutput out;
  switch (cmd.mode) {
    case core::CoordMode::kFollow:
    case core::CoordMode::kKing:
      out = followPath(pose, lookahead, cap);
      break;
    case core::CoordMode::kFlee:
      out = driveTo(pose, cmd.target, lookahead, cap, false);
      break;
    case core::CoordMode::kPushed:
      out = driveTo(pose, cmd.target, lookahead, cap, true);
      break;
    case core::CoordMode::kHold:
      out.status = FollowStatus::kHolding;
      return out;
  }
  keepArcClear(pose, out);
  return out;
}

double PathFollower::clearCarrot(const Vec2& pos, double s_closest, double lookahead) const {
  const ClearanceParams& g = guard_->params();
  // The chord may come no closer to a scan point than the plan itself does
  // over the same stretch (nor than the robot is now), capped at the wanted
  // clearance; 1 mm absorbs rounding where chord and plan coincide.
  const double base = std::min(g.body_radius + g.margin, guard_->clearance(pos, pos));
  const double s_min = 0.25 * p_.min_lookahead;
  double s = lookahead;
  for (;;) {
    const double need = std::min(base, pathClearance(s_closest, s_closest + s)) - 1e-3;
    if (s <= s_min || guard_->clearance(pos, pointAt(s_closest + s)) >= need) return s;
    s = std::max(0.7 * s, s_min);
  }
}

double PathFollower::pathClearance(double from, double to) const {
  auto it = std::upper_bound(arc_.begin(), arc_.begin() + static_cast<long>(size_), from);
  Vec2 prev = pointAt(from);
  double best = std::numeric_limits<double>::infinity();
  for (; it != arc_.begin() + static_cast<long>(size_) && *it < to; ++it) {
    const Vec2& q = pts_[static_cast<std::size_t>(it - arc_.begin())];
    best = std::min(best, guard_->clearance(prev, q));
    prev = q;
  }
  return std::min(best, guard_->clearance(prev, pointAt(to)));
}

void PathFollower::keepArcClear(const core::Pose2& pose, FollowOutput& out) const {
  if (guard_ == nullptr || !guard_->active() || out.cmd.v == 0.0) return;
  const ClearanceParams& g = guard_->params();
  const Vec2 pos = pose.position();
  const double need = std::min(g.body_radius, guard_->clearance(pos, pos));
  const double k = out.cmd.w / out.cmd.v;  // the arc's curvature, kept while v shrinks
  for (int halvings = 0; halvings < 5; ++halvings, out.cmd.v *= 0.5) {
    const double len = out.cmd.v * g.horizon, a = len * k;  // signed arc length and turn
    const Vec2 end_local = std::abs(a) < 1e-9 ? Vec2(len, 0.0)
                                              : Vec2(std::sin(a) / k, (1.0 - std::cos(a)) / k);
    if (guard_->clearance(pos, pose.apply(end_local)) >= need) {
      out.cmd.w = out.cmd.v * k;
      return;
    }
  }
  // The arc would touch: turn in place towards the carrot instead (a disc
  // turning in place touches nothing).
  const Vec2 local = pose.inverse().apply(out.carrot);
  const double bearing = out.cmd.v < 0.0 ? std::atan2(-local.y(), -local.x()) : std::atan2(local.y(), local.x());
  out.cmd = core::Twist2{};
  if (std::abs(bearing) > 1e-3) out.cmd.w = std::copysign(std::min(p_.rotate_speed, p_.max_w), bearing);
  out.status = FollowStatus::kRotating;
}

FollowOutput PathFollower::followPath(const core::Pose2& pose, double lookahead, double cap) {
  FollowOutput out;
  if (size_ == 0) return out;
  const Vec2 pos = pose.position();
  if (size_ == 1) return driveTo(pose, pts_[0], lookahead, cap, false);
  const std::size_t seg = closestSegment(pos);
  progress_ = seg;
  const core::Segment s{pts_[seg], pts_[seg + 1]};
  const double s_closest = arc_[seg] + core::closestParam(s, pos) * s.length();
  const double remaining = arc_[size_ - 1] - s_closest;
  const double to_goal = core::dist(pos, pts_[size_ - 1]);
  if (goal_reached_ || to_goal <= p_.goal_tolerance) {
    goal_reached_ = true;
    out.status = FollowStatus::kGoalReached;
    out.carrot = pts_[size_ - 1];
    out.distance_to_goal = to_goal;
    return out;
  }
  double ahead = lookahead;
  if (guard_ != nullptr && guard_->active()) {
    ahead = clearCarrot(pos, s_closest, lookahead);
    if (ahead < lookahead) cap = std::min(cap, std::max(p_.desired_speed * ahead / lookahead, p_.regulated_min_speed));
  }
  return pursue(pose, pointAt(s_closest + ahead), std::max(remaining, to_goal), cap, false);
}

FollowOutput PathFollower::driveTo(const core::Pose2& pose, const Vec2& target, double lookahead,
                                   double cap, bool may_reverse) {
  FollowOutput out;
  out.status = FollowStatus::kNoPath;
  if (!core::isFinite(target)) return out;
  const Vec2 pos = pose.position();
  const double d = core::dist(pos, target);
  out.distance_to_goal = d;
  out.carrot = target;
  if (d <= p_.goal_tolerance) {
    out.status = FollowStatus::kGoalReached;
    return out;
  }
  const Vec2 carrot = pos + std::min(lookahead, d) / d * (target - pos);
  const Vec2 local = pose.inverse().apply(target);
  const bool reverse = may_reverse && local.x() < 0.0 && d <= p_.max_reverse_distance;
  return pursue(pose, carrot, d, cap, reverse);
}

FollowOutput PathFollower::pursue(const core::Pose2& pose, const Vec2& carrot, double remaining,
                                  double cap, bool reverse) const {
  FollowOutput out;
  out.carrot = carrot;
  out.distance_to_goal = remaining;
  const Vec2 local = pose.inverse().apply(carrot);
  const double l2 = local.squaredNorm();
  const double k = l2 > 1e-12 ? 2.0 * local.y() / l2 : 0.0;
  out.curvature = k;
  // Bearing of the carrot from the direction of travel (the rear when reversing).
  const double bearing = reverse ? std::atan2(-local.y(), -local.x())
                                 : std::atan2(local.y(), local.x());
  if (std::abs(bearing) > p_.rotate_min_angle) {
    out.status = FollowStatus::kRotating;
    out.cmd.w = std::copysign(std::min(p_.rotate_speed, p_.max_w), bearing);
    return out;
  }
  double v = cap;
  const double radius = std::abs(k) > 1e-9 ? 1.0 / std::abs(k) : std::numeric_limits<double>::infinity();
  if (radius < p_.regulated_min_radius) {
    v = std::max(v * radius / p_.regulated_min_radius, std::min(p_.regulated_min_speed, cap));
  }
  if (p_.approach_distance > 0.0 && remaining < p_.approach_distance) {
    v = std::min(v, std::max(cap * remaining / p_.approach_distance,
                             std::min(p_.min_approach_speed, cap)));
  }
  if (std::abs(v * k) > p_.max_w) v = p_.max_w / std::abs(k);
  if (reverse) v = -v;
  out.cmd.v = v;
  out.cmd.w = v * k;
  out.status = FollowStatus::kFollowing;
  return out;
}

}  // namespace pecman::onboard
