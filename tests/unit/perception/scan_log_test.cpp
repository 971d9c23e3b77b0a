#include "shared/perception/scan_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "shared/core/walls_io.hpp"
#include "shared/perception/residual_tracker.hpp"

namespace pecman::perception {
namespace {

const std::string kLog = std::string(PECMAN_SOURCE_DIR) + "/tests/unit/perception/data/building41_person.scanlog";
const std::string kWalls = std::string(PECMAN_SOURCE_DIR) + "/tests/data/building41.walls";

TEST(ScanLog, ParseFormatRoundTrip) {
  const std::string text =
      "# c\nscanlog 1\nbeams 3 -1 1 0.1 10\ntruth 0 7 1 2 0.5 0 0.3\nscan 0 1 2 0.5 1.5 0 2.25\n"
      "scan 0.1 1 2 0.5 1.5 3 2.25 # trailing comment\n";
  const auto log = parseScanLog(text, "t.scanlog");
  ASSERT_TRUE(log.ok()) << log.error().message;
  ASSERT_EQ(log->scans.size(), 2u);
  EXPECT_EQ(log->scans[0].scan.ranges[2], 2.25f);
  EXPECT_DOUBLE_EQ(log->scans[1].sensor.yaw, 0.5);
  ASSERT_EQ(log->truth.size(), 1u);
  EXPECT_EQ(log->truth[0].obstacle.id, 7u);
  const auto again = parseScanLog(formatScanLog(*log, 3, "x"), "again");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->scans[1].scan.ranges, log->scans[1].scan.ranges);
}

TEST(ScanLog, ErrorsNameTheLine) {
  const auto bad = parseScanLog("scanlog 1\nbeams 2 0 1 0 5\nscan 0 0 0 0 1\n", "b.scanlog");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("b.scanlog:3"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(parseScanLog("beams 2 0 1 0 5\n", "x").ok());
  EXPECT_FALSE(parseScanLog("scanlog 1\nscan 0 0 0 0\n", "x").ok());
  EXPECT_FALSE(parseScanLog("scanlog 1\nbeams 1 0 1 0 5\nscan 0 0 0 0 abc\n", "x").ok());
  EXPECT_FALSE(parseScanLog("scanlog 1\nbogus 1\n", "x").ok());
}

// The committed SYNTHETIC recording (pecman-gen-scanlog): one walking person
// in the building41 corridor must be found after 1 s, near the truth, with
// its velocity; spurious returns and dropouts must not create obstacles.
TEST(ScanLogReplay, Building41PersonIsTracked) {
  const auto log = loadScanLog(kLog);
  ASSERT_TRUE(log.ok()) << log.error().message;
  const auto map = core::loadWallsFile(kWalls);
  ASSERT_TRUE(map.ok()) << map.error().message;
  ASSERT_EQ(log->scans.size(), log->truth.size());
  TrackerParams p;
  ResidualTracker tr(p);
  int confirmed = 0, extra = 0;
  double worst = 0.0;
  core::Vec2 last_vel(0, 0);
  for (std::size_t k = 0; k < log->scans.size(); ++k) {
    const ScanRecord& s = log->scans[k];
    const auto obs = tr.update(s.t, s.scan, s.sensor, *map);
    const core::TrackedObstacle& truth = log->truth[k].obstacle;
    if (s.t < p.persistence - 1e-9) {
      EXPECT_TRUE(obs.empty()) << "t=" << s.t;
      continue;
    }
    if (obs.empty()) continue;
    ++confirmed;
    extra += static_cast<int>(obs.size()) - 1;
    worst = std::max(worst, core::dist(obs[0].pos, truth.pos));
    last_vel = obs[0].vel;
  }
  std::printf("replay: %d/%zu scans with the person confirmed, worst error %.3f m, final v (%.2f, %.2f)\n",
              confirmed, log->scans.size(), worst, last_vel.x(), last_vel.y());
  const int after = static_cast<int>(log->scans.size()) - static_cast<int>(p.persistence * 10);
  EXPECT_GE(confirmed, after - 2);  // tracked in (nearly) every scan once confirmed
  EXPECT_EQ(extra, 0);              // no phantom obstacles
  EXPECT_LT(worst, 0.3);
  EXPECT_NEAR(last_vel.x(), -0.8, 0.25);
  EXPECT_NEAR(last_vel.y(), 0.0, 0.25);
}

}  // namespace
}  // namespace pecman::perception
