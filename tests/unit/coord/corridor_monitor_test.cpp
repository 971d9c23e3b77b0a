// TrialMonitor (deadlock and contact detection), snapshot selection and the
// renderer's output files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/videoio.hpp>
#include <vector>

#include "tools/sim/corridor/corridor_monitor.hpp"
#include "tools/sim/corridor/corridor_render.hpp"

namespace pecman::sim::corridor {
namespace {

struct Views {
  explicit Views(std::vector<Vec2> pos, std::vector<Vec2> goals) {
    for (std::size_t i = 0; i < pos.size(); ++i) {
      AgentView v;
      v.id = static_cast<int>(i);
      v.pos = pos[i];
      v.goal = goals[i];
      views.push_back(v);
    }
    cmds.resize(pos.size());
  }
  std::vector<AgentView> views;
  std::vector<core::CoordCommand> cmds;
};

const core::WallMap kNoWalls(core::Box{Vec2(-50, -50), Vec2(50, 50)});

TEST(TrialMonitor, NoProgressForTSecondsIsADeadlock) {
  CorridorTrial out;
  TrialMonitor m(nullptr, nullptr, 10.0, 0.1, false, out);
  Views w({Vec2(0, 0), Vec2(5, 0)}, {Vec2(10, 0), Vec2(-10, 0)});
  double t = 0.0;
  for (; t < 9.9; t += 0.05) m.step(t, 0.05, w.views, kNoWalls, w.cmds);
  EXPECT_FALSE(m.deadlocked());
  // Jitter below the progress threshold does not count.
  w.views[0].pos.x() += 0.05;
  for (; t < 10.2; t += 0.05) m.step(t, 0.05, w.views, kNoWalls, w.cmds);
  EXPECT_TRUE(m.deadlocked());
}

TEST(TrialMonitor, SteadyProgressOrAnArrivalIsNotADeadlock) {
  CorridorTrial out;
  TrialMonitor m(nullptr, nullptr, 2.0, 0.1, false, out);
  Views w({Vec2(0, 0), Vec2(5, 0)}, {Vec2(10, 0), Vec2(-10, 0)});
  for (double t = 0.0; t < 6.0; t += 0.05) {
    w.views[0].pos.x() += 0.02;  // 0.4 m/s: 0.1 m every 0.25 s
    m.step(t, 0.05, w.views, kNoWalls, w.cmds);
  }
  EXPECT_FALSE(m.deadlocked());
  CorridorTrial out2;
  TrialMonitor m2(nullptr, nullptr, 2.0, 0.1, false, out2);
  Views v({Vec2(0, 0), Vec2(5, 0)}, {Vec2(10, 0), Vec2(-10, 0)});
  double t = 0.0;
  for (; t < 1.9; t += 0.05) m2.step(t, 0.05, v.views, kNoWalls, v.cmds);
  v.views[1].active = false;  // arrives: progress
  for (; t < 3.8; t += 0.05) m2.step(t, 0.05, v.views, kNoWalls, v.cmds);
  EXPECT_FALSE(m2.deadlocked());
  for (; t < 4.2; t += 0.05) m2.step(t, 0.05, v.views, kNoWalls, v.cmds);
  EXPECT_TRUE(m2.deadlocked());
  // Arrival at about 1.9 s, nothing after it until the last step (4.15 s).
  EXPECT_NEAR(out2.longest_stall_s, 2.25, 0.1);
  EXPECT_DOUBLE_EQ(out2.longest_no_arrival_s, out2.longest_stall_s);
}

TEST(TrialMonitor, ContactsAreCountedOncePerOnsetWithTheirCommands) {
  CorridorTrial out;
  TrialMonitor m(nullptr, nullptr, 10.0, 0.1, true, out);
  Views w({Vec2(0, 0), Vec2(1.5, 0)}, {Vec2(10, 0), Vec2(-10, 0)});
  m.step(0.0, 0.05, w.views, kNoWalls, w.cmds);
  w.views[1].pos = Vec2(0.9, 0);  // overlapping by 0.1 m
  m.step(0.05, 0.05, w.views, kNoWalls, w.cmds);
  m.step(0.10, 0.05, w.views, kNoWalls, w.cmds);  // still in contact: same contact
  EXPECT_EQ(out.robot_contacts, 1);
  EXPECT_EQ(out.contact_steps, 2);
  EXPECT_NEAR(out.min_gap_m, -0.1, 1e-9);
  ASSERT_EQ(out.contact_log.size(), 1u);
  EXPECT_EQ(out.contact_log[0].mode_a, core::CoordMode::kFollow);
  w.views[1].pos = Vec2(1.2, 0);
  m.step(0.15, 0.05, w.views, kNoWalls, w.cmds);
  w.views[1].pos = Vec2(0.95, 0);
  m.step(0.20, 0.05, w.views, kNoWalls, w.cmds);
  EXPECT_EQ(out.robot_contacts, 2);
  EXPECT_EQ(out.frames.size(), 5u);
}

std::vector<Frame> framesWithKings(const std::vector<int>& kings) {
  std::vector<Frame> f(kings.size());
  for (std::size_t i = 0; i < kings.size(); ++i) {
    f[i].t = 0.05 * static_cast<double>(i);
    f[i].king = kings[i];
    f[i].pos = {Vec2(1, 1)};
    f[i].active = {1};
    f[i].mode = {core::CoordMode::kFollow};
    f[i].target = {Vec2(1, 1)};
  }
  return f;
}

TEST(Snapshots, TwoReignsGetHalfThePanelsEach) {
  std::vector<int> kings(100, 2);
  for (std::size_t i = 40; i < 70; ++i) kings[i] = 0;
  for (std::size_t i = 70; i < 100; ++i) kings[i] = 1;
  const auto idx = snapshotFrames(framesWithKings(kings), 8);
  ASSERT_EQ(idx.size(), 8u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(kings[idx[k]], 2) << k;
  for (int k = 4; k < 8; ++k) EXPECT_EQ(kings[idx[k]], 0) << k;
  EXPECT_EQ(idx.front(), 0u);
  EXPECT_EQ(idx[3], 39u);
  EXPECT_EQ(idx[4], 40u);
  EXPECT_EQ(idx[7], 69u);
}

TEST(Snapshots, WithoutKingsThePanelsSpanTheTrial) {
  const auto idx = snapshotFrames(framesWithKings(std::vector<int>(50, -1)), 8);
  ASSERT_EQ(idx.size(), 8u);
  EXPECT_EQ(idx.front(), 0u);
  EXPECT_EQ(idx.back(), 49u);
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
}

TEST(Render, FigureAndAnimationFilesAreWritten) {
  CorridorTrial t;
  auto s = makeCorridorScenario(CorridorSpec{}, 2, 1);
  ASSERT_TRUE(s.ok());
  t.scenario = *s;
  std::vector<int> kings(40, 0);
  for (std::size_t i = 20; i < 40; ++i) kings[i] = 1;
  t.frames = framesWithKings(kings);
  for (std::size_t i = 0; i < t.frames.size(); ++i) {
    Frame& f = t.frames[i];
    f.pos = {s->starts[0] + Vec2(0.1 * static_cast<double>(i), 0), s->starts[1]};
    f.active = {1, 1};
    f.mode = {core::CoordMode::kKing, core::CoordMode::kFlee};
    f.target = {f.pos[0], s->starts[1] + Vec2(0, 1)};
  }
  const auto dir = std::filesystem::temp_directory_path() / "pecman_corridor_render_test";
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "fig.png").string();
  ASSERT_TRUE(writeSnapshotFigure(t, 0.5, "test", png).ok());
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  auto video = writeAnimation(t, 0.5, "test", (dir / "anim").string());
  ASSERT_TRUE(video.ok()) << video.error().message;
  EXPECT_GT(std::filesystem::file_size(*video), 1000u);
  cv::VideoCapture cap(*video);
  ASSERT_TRUE(cap.isOpened()) << *video;
  int frames = 0;
  for (cv::Mat m; cap.read(m);) ++frames;
  EXPECT_EQ(frames, static_cast<int>(t.frames.size())) << "one video frame per recorded step";
  std::filesystem::remove_all(dir);
  CorridorTrial empty;
  EXPECT_FALSE(writeSnapshotFigure(empty, 0.5, "x", png).ok());
}

}  // namespace
}  // namespace pecman::sim::corridor
