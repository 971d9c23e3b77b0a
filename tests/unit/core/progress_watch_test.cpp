// ProgressWatch: stuck after the window without progress, once per episode;
// approaching or moving is progress; a new goal or idling ends an episode.
#include <gtest/gtest.h>

#include "shared/core/progress_watch.hpp"

namespace pecman::core {
namespace {

using Event = ProgressWatch::Event;

TEST(ProgressWatch, StandingStillIsStuckOnceAfterTheWindow) {
  ProgressWatch w(ProgressParams{10.0, 0.5, 2.0});
  const Vec2 goal(20, 0);
  EXPECT_EQ(w.update(0.0, Vec2(0, 0), goal), Event::kNone);
  EXPECT_EQ(w.update(9.9, Vec2(0.3, 0), goal), Event::kNone);  // 0.3 m nearer: not progress
  EXPECT_EQ(w.update(10.0, Vec2(0.3, 0), goal), Event::kStuck);
  EXPECT_TRUE(w.stuck());
  EXPECT_EQ(w.update(15.0, Vec2(0.3, 0), goal), Event::kNone);  // reported once
  EXPECT_EQ(w.episodes(), 1);
  EXPECT_DOUBLE_EQ(w.stuckTime(15.0), 15.0);  // counted from the last progress
  EXPECT_EQ(w.update(16.0, Vec2(1.0, 0), goal), Event::kEnded);  // 1 m nearer
  EXPECT_FALSE(w.stuck());
  EXPECT_DOUBLE_EQ(w.lastEpisode(), 16.0);
  EXPECT_DOUBLE_EQ(w.stuckTime(30.0), 16.0);
  EXPECT_DOUBLE_EQ(w.longest(30.0), 16.0);
  EXPECT_EQ(w.update(25.9, Vec2(1.0, 0), goal), Event::kNone);
  EXPECT_EQ(w.update(26.0, Vec2(1.0, 0), goal), Event::kStuck);
  EXPECT_EQ(w.episodes(), 2);
}

TEST(ProgressWatch, DrivingSteadilyOrADetourIsProgress) {
  ProgressWatch w(ProgressParams{10.0, 0.5, 2.0});
  const Vec2 goal(100, 0);
  for (int k = 0; k <= 600; ++k) {  // 0.2 m/s towards the goal for 60 s
    ASSERT_EQ(w.update(k * 0.1, Vec2(k * 0.02, 0), goal), Event::kNone) << k;
  }
  ProgressWatch d(ProgressParams{10.0, 0.5, 2.0});
  for (int k = 0; k <= 600; ++k) {  // away from the goal on a detour at 0.5 m/s
    ASSERT_EQ(d.update(k * 0.1, Vec2(-k * 0.05, k * 0.01), goal), Event::kNone) << k;
  }
  EXPECT_EQ(d.episodes(), 0);
  ProgressWatch o(ProgressParams{10.0, 0.5, 2.0});
  Event last = Event::kNone;
  for (int k = 0; k <= 200 && last == Event::kNone; ++k) {  // oscillating 1 m back and forth
    last = o.update(k * 0.1, Vec2((k / 10) % 2 ? 1.0 : 0.0, 0), goal);
  }
  EXPECT_EQ(last, Event::kStuck);
}

TEST(ProgressWatch, ANewGoalOrIdlingEndsAnEpisode) {
  ProgressWatch w(ProgressParams{5.0, 0.5, 2.0});
  EXPECT_EQ(w.update(0.0, Vec2(0, 0), Vec2(10, 0)), Event::kNone);
  EXPECT_EQ(w.update(5.0, Vec2(0, 0), Vec2(10, 0)), Event::kStuck);
  EXPECT_EQ(w.update(6.0, Vec2(0, 0), Vec2(-10, 0)), Event::kEnded);  // new goal
  EXPECT_EQ(w.update(10.9, Vec2(0, 0), Vec2(-10, 0)), Event::kNone);  // window from the new goal
  EXPECT_EQ(w.update(11.0, Vec2(0, 0), Vec2(-10, 0)), Event::kStuck);
  EXPECT_EQ(w.idle(12.0), Event::kEnded);
  EXPECT_EQ(w.idle(13.0), Event::kNone);
  EXPECT_DOUBLE_EQ(w.sinceProgress(13.0), 0.0);
  EXPECT_EQ(w.update(20.0, Vec2(0, 0), Vec2(-10, 0)), Event::kNone);  // watching again from now
  EXPECT_EQ(w.episodes(), 2);
}

}  // namespace
}  // namespace pecman::core
