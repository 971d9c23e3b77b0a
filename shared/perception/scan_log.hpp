// Scan logs: a plain-text recording of LiDAR scans with the sensor pose and
// optional ground truth, for replaying perception offline.
//
//   # comments anywhere (rest of the line)
//   scanlog 1
//   beams N ANGLE_MIN ANGLE_INCREMENT RANGE_MIN RANGE_MAX
//   scan T X Y YAW r_0 ... r_{N-1}       sensor pose in the map frame; r = 0: no return
//   truth T ID X Y VX VY RADIUS          optional ground truth of an obstacle at T
//
// Units: s, m, rad. Parse errors name "<source>:<line>" and what was expected.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shared/core/fleet_types.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::perception {

struct ScanRecord {
  double t = 0.0;
  core::Pose2 sensor;
  core::LaserScan scan;
};

struct TruthRecord {
  double t = 0.0;
  core::TrackedObstacle obstacle;
};

struct ScanLog {
  std::vector<ScanRecord> scans;
  std::vector<TruthRecord> truth;
};

core::Result<ScanLog> parseScanLog(std::string_view text, std::string_view source);
/// Largest accepted scan log file [bytes].
inline constexpr std::size_t kMaxScanLogBytes = std::size_t{256} << 20;
/// Reads a regular file (infra::readRegularFile: no FIFO or device) and parses it.
core::Result<ScanLog> loadScanLog(const std::string& path);
/// Writes a log (ranges with `decimals` digits). All scans must share the
/// first scan's beam layout.
std::string formatScanLog(const ScanLog& log, int decimals, std::string_view header_comment);

}  // namespace pecman::perception
