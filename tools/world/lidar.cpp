#include "tools/world/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pecman::world {

void castScan(const core::WallMap& walls, const core::Pose2& sensor, std::span<const core::Circle> bodies,
              const LidarParams& params, core::Rng* noise, ScanBuffer& out) {
  const int n = std::max(1, params.rays);
  const auto un = static_cast<std::size_t>(n);
  out.ranges.resize(un);
  out.ends.resize(un);
  out.grid_range.resize(un);
  out.angle_min = -M_PI;
  out.angle_increment = 2.0 * M_PI / n;
  const core::Vec2 origin = sensor.position();
  const double rmax = params.range_max;
  constexpr float kInf = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < un; ++k) {
    const double a = sensor.yaw + out.angle_min + static_cast<double>(k) * out.angle_increment;
    const core::Vec2 dir(std::cos(a), std::sin(a));
    double best = rmax;
    RayEnd end = RayEnd::kNoReturn;
    if (const auto h = walls.rayCast(origin, dir, rmax)) {
      best = h->range;
      end = RayEnd::kWall;
    }
    for (const core::Circle& c : bodies) {
      if (const auto d = core::rayCircle(origin, dir, c); d && *d < best) {
        best = *d;
        end = RayEnd::kBody;
      }
    }
    out.ends[k] = end;
    if (end == RayEnd::kNoReturn) {
      out.ranges[k] = kInf;
      out.grid_range[k] = static_cast<float>(rmax);
      continue;
    }
    if (best < params.range_min) {
      out.ranges[k] = -kInf;
      out.grid_range[k] = static_cast<float>(best);
      continue;
    }
    double measured = best;
    if (noise != nullptr && params.noise_sigma > 0.0) measured += params.noise_sigma * noise->normal();
    measured = std::clamp(measured, params.range_min, rmax);
    out.ranges[k] = static_cast<float>(measured);
    out.grid_range[k] = static_cast<float>(measured);
  }
}

void insertScan(OccupancyBuilder& grid, const ScanBuffer& scan, const core::Pose2& sensor_in_grid) {
  const core::Vec2 o = sensor_in_grid.position();
  for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
    const double a = sensor_in_grid.yaw + scan.angle_min + static_cast<double>(k) * scan.angle_increment;
    const double r = scan.grid_range[k];
    grid.insertRay(o, o + r * core::Vec2(std::cos(a), std::sin(a)), scan.ends[k]);
  }
}

}  // namespace pecman::world
