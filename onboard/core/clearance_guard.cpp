#include "onboard/core/clearance_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pecman::onboard {

core::Result<void> ClearanceParams::validate() const {
  const auto bad = [](const char* key, double v, const char* want) {
    return core::makeError(std::string("follower.") + key + " = " + std::to_string(v) + ": expected " + want);
  };
  if (!std::isfinite(body_radius) || body_radius <= 0.0) return bad("body_radius", body_radius, "> 0 [m]");
  if (!std::isfinite(margin) || margin < 0.0 || margin > 5.0) return bad("clearance_margin", margin, "in [0, 5] [m]");
  if (!std::isfinite(horizon) || horizon < 0.0 || horizon > 10.0) return bad("clearance_horizon", horizon, "in [0, 10] [s]");
  if (!std::isfinite(max_scan_age) || max_scan_age <= 0.0) return bad("clearance_scan_age", max_scan_age, "> 0 [s]");
  if (max_points < 16 || max_points > 65536) {
    return bad("clearance_points", static_cast<double>(max_points), "in [16, 65536]");
  }
  return {};
}

ClearanceGuard::ClearanceGuard(const ClearanceParams& p)
    : p_(p), pts_(std::max<std::uint32_t>(p.max_points, 1)), near_(std::max<std::uint32_t>(p.max_points, 1)) {}

void ClearanceGuard::setScan(double t, const core::LaserScan& scan, const core::Pose2& sensor) {
  n_ = 0;
  if (!p_.enabled) return;
  scan_t_ = t;
  std::size_t valid = 0;
  const auto ok = [&scan](float r) {
    const double d = r;
    return std::isfinite(d) && d >= scan.range_min && d <= scan.range_max;
  };
  for (const float r : scan.ranges) valid += ok(r) ? 1 : 0;
  // Keep every k-th valid return so at most max_points remain.
  const std::size_t k = valid == 0 ? 1 : (valid + pts_.size() - 1) / pts_.size();
  std::size_t seen = 0;
  for (std::size_t i = 0; i < scan.ranges.size() && n_ < pts_.size(); ++i) {
    const double r = scan.ranges[i];
    if (!ok(scan.ranges[i]) || seen++ % k != 0) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    pts_[n_++] = sensor.apply(core::Vec2(r * std::cos(a), r * std::sin(a)));
  }
}

void ClearanceGuard::prepare(double t, const core::Vec2& pos, double reach) {
  near_n_ = 0;
  if (!p_.enabled || !(t - scan_t_ <= p_.max_scan_age)) return;
  const double r2 = reach * reach;
  for (std::size_t i = 0; i < n_; ++i) {
    if ((pts_[i] - pos).squaredNorm() <= r2) near_[near_n_++] = pts_[i];
  }
}

double ClearanceGuard::clearance(const core::Vec2& a, const core::Vec2& b) const {
  double best = std::numeric_limits<double>::infinity();
  const core::Segment s{a, b};
  for (std::size_t i = 0; i < near_n_; ++i) best = std::min(best, core::pointSegmentDistance2(near_[i], s));
  return std::sqrt(best);
}

}  // namespace pecman::onboard
