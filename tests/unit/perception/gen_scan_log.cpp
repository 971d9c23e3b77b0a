// pecman-gen-scanlog: writes the SYNTHETIC scan log used by the perception
// tests (there are no real LiDAR recordings in this repository).
//
//   pecman-gen-scanlog WALLS OUT [--seed N]
//
// Scenario (fixed, deterministic for a seed): a robot drives along the
// corridor of WALLS (meant for tests/data/building41.walls) from (2, 16) in
// +x at 0.3 m/s; a person (disc, radius 0.25 m) walks towards it from
// (8, 15.2) at 0.8 m/s and passes it on its right. A 720-beam (0.5 deg)
// LiDAR at the robot's centre scans at 10 Hz for 5 s: ray cast against the walls and the person, Gaussian range
// noise sigma 1 cm, 1 % dropouts (range 0) and 0.5 % spurious short returns.
// Ground truth of the person is logged with every scan.
#include <cstdio>
#include <fstream>
#include <string>

#include "shared/core/rng.hpp"
#include "shared/core/walls_io.hpp"
#include "shared/perception/scan_log.hpp"

int main(int argc, char** argv) {
  using namespace pecman;
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--seed")) {
    std::fprintf(stderr, "usage: pecman-gen-scanlog WALLS OUT [--seed N]\n");
    return 2;
  }
  const auto map = core::loadWallsFile(argv[1]);
  if (!map) {
    std::fprintf(stderr, "pecman-gen-scanlog: %s\n", map.error().message.c_str());
    return 1;
  }
  const std::uint64_t seed = argc == 5 ? std::stoull(argv[4]) : 41;
  core::Rng rng(seed);
  constexpr int kBeams = 720;
  constexpr double kRate = 10.0, kDuration = 5.0, kSigma = 0.01, kRadius = 0.25;
  perception::ScanLog log;
  for (int k = 0; k <= static_cast<int>(kDuration * kRate); ++k) {
    const double t = k / kRate;
    perception::ScanRecord rec;
    rec.t = t;
    rec.sensor = core::Pose2{2.0 + 0.3 * t, 16.0, 0.0};
    rec.scan.angle_min = -M_PI;
    rec.scan.angle_increment = 2.0 * M_PI / kBeams;
    rec.scan.range_min = 0.1;
    rec.scan.range_max = 10.0;
    const core::Circle person{core::Vec2(8.0 - 0.8 * t, 15.2), kRadius};
    for (int i = 0; i < kBeams; ++i) {
      const double a = rec.scan.angle_min + i * rec.scan.angle_increment;
      const core::Vec2 dir(std::cos(a), std::sin(a));
      double r = rec.scan.range_max + 1.0;
      if (const auto hit = map->rayCast(rec.sensor.position(), dir, rec.scan.range_max)) r = hit->range;
      if (const auto hp = core::rayCircle(rec.sensor.position(), dir, person)) r = std::min(r, *hp);
      const double u = rng.uniform();
      if (u < 0.01) {
        r = 0.0;  // dropout
      } else if (u < 0.015) {
        r = rng.uniform(0.3, std::min(r, rec.scan.range_max));  // spurious return
      } else if (r <= rec.scan.range_max) {
        r += kSigma * rng.normal();
      } else {
        r = 0.0;  // nothing within range
      }
      rec.scan.ranges.push_back(static_cast<float>(r));
    }
    log.scans.push_back(std::move(rec));
    perception::TruthRecord truth;
    truth.t = t;
    truth.obstacle.id = 1;
    truth.obstacle.pos = person.c;
    truth.obstacle.vel = core::Vec2(-0.8, 0.0);
    truth.obstacle.radius = kRadius;
    log.truth.push_back(truth);
  }
  std::ofstream out(argv[2]);
  out << perception::formatScanLog(
      log, 2,
      "SYNTHETIC scan log, not a real recording: written by pecman-gen-scanlog\n"
      "(tests/unit/perception/gen_scan_log.cpp) from tests/data/building41.walls, seed " +
          std::to_string(seed) +
          ".\nRobot drives +x at 0.3 m/s along the corridor (y = 16); a person (r = 0.25 m)\n"
          "walks -x at 0.8 m/s from (8, 15.2). 720 beams, 10 Hz, noise 1 cm, 1 % dropouts,\n"
          "0.5 % spurious returns. 'truth' lines give the person's true state.");
  return out ? 0 : 1;
}
