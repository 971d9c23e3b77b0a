// Conversions for sensor_msgs/LaserScan (see header.hpp for the conventions).
#pragma once

#include "shared/core/sensor_types.hpp"
#include "shared/msg/header.hpp"
#include "shared/msg/sample.hpp"

namespace pecman::msg {

/// Validates and copies a scan. Errors: header; a non-finite angle_min,
/// angle_max or angle_increment; angle_increment == 0 with more than one
/// range; range_min not finite or < 0; range_max not finite or <= range_min;
/// more than limits.max_scan_ranges ranges; intensities neither empty nor as
/// long as ranges. Range values themselves may be NaN/inf ("no return").
/// angle_max, time_increment, scan_time and intensities are not kept.
Result<Stamped<core::LaserScan>> fromDds(const idl::LaserScan& m, const DecodeLimits& limits = {});

/// Per-scan timing the plain type does not carry [s].
struct ScanTiming {
  double time_increment = 0.0;  ///< between two measurements
  double scan_time = 0.0;       ///< between two scans
};

/// angle_max = angle_min + (n - 1) * angle_increment (angle_min for n = 0);
/// intensities empty. Error for non-finite angles/limits.
Result<Sample<idl::LaserScan>> toLaserScanMsg(const core::LaserScan& scan, const Header& header,
                                              const ScanTiming& timing = {});

}  // namespace pecman::msg
