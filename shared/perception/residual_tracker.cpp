#include "shared/perception/residual_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pecman::perception {

using core::Vec2;

core::Result<void> TrackerParams::validate() const {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  const struct {
    const char* name;
    double v;
    bool ok;
    const char* expected;
  } fields[] = {
      {"residual_distance", residual_distance, pos(residual_distance), "> 0 [m]"},
      {"cluster_gap", cluster_gap, pos(cluster_gap), "> 0 [m]"},
      {"min_points", static_cast<double>(min_points), min_points >= 1, ">= 1"},
      {"persistence", persistence, std::isfinite(persistence) && persistence >= 0.0, ">= 0 [s]"},
      {"max_cluster_radius", max_cluster_radius, pos(max_cluster_radius), "> 0 [m]"},
      {"min_radius", min_radius, std::isfinite(min_radius) && min_radius >= 0.0 &&
                                     min_radius <= max_cluster_radius,
       "in [0, max_cluster_radius] [m]"},
      {"association_gate", association_gate, pos(association_gate), "> 0 [m]"},
      {"track_timeout", track_timeout, pos(track_timeout), "> 0 [s]"},
      {"alpha", alpha, alpha > 0.0 && alpha <= 1.0, "in (0, 1]"},
      {"beta", beta, beta >= 0.0 && beta <= 1.0, "in [0, 1]"},
      {"max_points", static_cast<double>(max_points), max_points >= 1 && max_points <= 1u << 20,
       "in [1, 1048576]"},
      {"max_clusters", static_cast<double>(max_clusters), max_clusters >= 1 && max_clusters <= 65536,
       "in [1, 65536]"},
      {"max_tracks", static_cast<double>(max_tracks), max_tracks >= 1 && max_tracks <= 65536,
       "in [1, 65536]"},
  };
  for (const auto& f : fields) {
    if (!f.ok) {
      return core::makeError(std::string("perception.") + f.name + " = " + std::to_string(f.v) +
                             ": expected " + f.expected);
    }
  }
  return {};
}

ResidualTracker::ResidualTracker(const TrackerParams& p)
    : p_(p), pts_(std::max<std::uint32_t>(p.max_points, 1)),
      residual_(std::max<std::uint32_t>(p.max_points, 1)),
      clusters_(std::max<std::uint32_t>(p.max_clusters, 1)),
      tracks_(std::max<std::uint32_t>(p.max_tracks, 1)),
      out_(std::max<std::uint32_t>(p.max_tracks, 1)) {}

void ResidualTracker::reset() {
  ntracks_ = nout_ = nclusters_ = npts_ = 0;
  last_t_ = -1e300;
}

void ResidualTracker::collectPoints(const core::LaserScan& scan, const core::Pose2& sensor,
                                    const core::WallMap& map, std::span<const core::Circle> exclude) {
  npts_ = 0;
  const double d = p_.residual_distance;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = static_cast<double>(scan.ranges[i]);
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max || r <= 0.0) continue;
    if (npts_ == pts_.size()) {
      ++stats_.dropped_points;
      continue;
    }
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Vec2 q = sensor.apply(Vec2(r * std::cos(a), r * std::sin(a)));
    bool res = map.nearestWallDistance(q, d) >= d;
    for (const core::Circle& c : exclude) {
      if (res && core::dist2(q, c.c) <= c.r * c.r) res = false;
    }
    pts_[npts_] = q;
    residual_[npts_] = res ? 1 : 0;
    ++npts_;
  }
}

void ResidualTracker::closeCluster(std::size_t first, std::size_t last, const Vec2& sensor_pos) {
  const std::size_t n = (last + npts_ - first) % npts_ + 1;
  if (n < p_.min_points) return;
  Vec2 sum(0.0, 0.0);
  for (std::size_t k = 0; k < n; ++k) sum += pts_[(first + k) % npts_];
  const Vec2 centroid = sum / static_cast<double>(n);
  double spread = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    spread = std::max(spread, core::dist(pts_[(first + k) % npts_], centroid));
  }
  const double chord = core::dist(pts_[first], pts_[last]);
  const double radius = std::max({p_.min_radius, 0.5 * chord, spread});
  if (radius > p_.max_cluster_radius) return;
  if (nclusters_ == clusters_.size()) {
    ++stats_.dropped_clusters;
    return;
  }
  Vec2 away = centroid - sensor_pos;
  const double len = away.norm();
  away = len > 1e-9 ? Vec2(away / len) : Vec2(0.0, 0.0);
  clusters_[nclusters_++] = Cluster{centroid + (2.0 / M_PI) * radius * away, radius};
}

void ResidualTracker::buildClusters(const Vec2& sensor_pos) {
  nclusters_ = 0;
  std::size_t start = npts_;
  for (std::size_t i = 0; i < npts_; ++i) {
    if (!residual_[i]) {
      start = i;
      break;
    }
  }
  if (start == npts_) {  // every point residual (or none): one candidate
    if (npts_ > 0) closeCluster(0, npts_ - 1, sensor_pos);
    return;
  }
  // Walk once around the ring starting after a non-residual point, so runs
  // never straddle the start and the last/first beams join naturally.
  bool open = false;
  std::size_t first = 0, prev = 0;
  for (std::size_t k = 1; k <= npts_; ++k) {
    const std::size_t i = (start + k) % npts_;
    const bool res = residual_[i] != 0;
    if (open && (!res || core::dist(pts_[prev], pts_[i]) > p_.cluster_gap)) {
      closeCluster(first, prev, sensor_pos);
      open = false;
    }
    if (res) {
      if (!open) {
        first = i;
        open = true;
      }
      prev = i;
    }
  }
  if (open) closeCluster(first, prev, sensor_pos);
}

void ResidualTracker::associate(double t) {
  for (std::size_t j = 0; j < ntracks_; ++j) tracks_[j].updated = false;
  for (std::size_t c = 0; c < nclusters_; ++c) {
    const Cluster& cl = clusters_[c];
    std::size_t best = ntracks_;
    double best_d = p_.association_gate;
    for (std::size_t j = 0; j < ntracks_; ++j) {
      const Track& tr = tracks_[j];
      if (tr.updated) continue;
      const double d = core::dist(tr.pos + (t - tr.last_seen) * tr.vel, cl.centre);
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    if (best < ntracks_) {
      Track& tr = tracks_[best];
      const double dt = t - tr.last_seen;
      const Vec2 pred = tr.pos + dt * tr.vel;
      const Vec2 r = cl.centre - pred;
      if (tr.first_seen == tr.last_seen && dt > 0.0) {
        tr.vel = (cl.centre - tr.pos) / dt;  // second sighting: difference quotient
        tr.pos = cl.centre;
      } else {
        tr.pos = pred + p_.alpha * r;
        if (dt > 0.0) tr.vel += (p_.beta / dt) * r;
      }
      tr.radius = 0.7 * tr.radius + 0.3 * cl.radius;
      tr.last_seen = t;
      tr.updated = true;
    } else if (ntracks_ < tracks_.size()) {
      tracks_[ntracks_++] = Track{next_id_++, cl.centre, Vec2(0.0, 0.0), cl.radius, t, t, true};
      if (next_id_ == 0) next_id_ = 1;
    } else {
      ++stats_.dropped_clusters;
    }
  }
  std::size_t keep = 0;
  for (std::size_t j = 0; j < ntracks_; ++j) {
    if (t - tracks_[j].last_seen <= p_.track_timeout) tracks_[keep++] = tracks_[j];
  }
  ntracks_ = keep;
}

void ResidualTracker::publish(double t) {
  nout_ = 0;
  for (std::size_t j = 0; j < ntracks_; ++j) {
    const Track& tr = tracks_[j];
    if (tr.last_seen - tr.first_seen + 1e-6 < p_.persistence) continue;
    core::TrackedObstacle o;
    o.id = tr.id;
    o.pos = tr.pos + (t - tr.last_seen) * tr.vel;
    o.vel = tr.vel;
    o.radius = tr.radius;
    out_[nout_++] = o;
  }
}

std::span<const core::TrackedObstacle> ResidualTracker::update(double t, const core::LaserScan& scan,
                                                               const core::Pose2& sensor,
                                                               const core::WallMap& map,
                                                               std::span<const core::Circle> exclude) {
  if (!std::isfinite(t) || !std::isfinite(sensor.x) || !std::isfinite(sensor.y) ||
      !std::isfinite(sensor.yaw)) {
    return obstacles();
  }
  if (t < last_t_) reset();
  last_t_ = t;
  collectPoints(scan, sensor, map, exclude);
  buildClusters(sensor.position());
  associate(t);
  publish(t);
  stats_.points = static_cast<std::uint32_t>(npts_);
  stats_.residual = static_cast<std::uint32_t>(std::count(residual_.begin(), residual_.begin() + static_cast<long>(npts_), 1));
  stats_.clusters = static_cast<std::uint32_t>(nclusters_);
  stats_.tracks = static_cast<std::uint32_t>(ntracks_);
  return obstacles();
}

}  // namespace pecman::perception
