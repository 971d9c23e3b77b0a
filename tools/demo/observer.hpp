// Observer: the demo launcher's DDS recorder and "operator".
//
// Subscribes, per robot, to /<r>/tracked_pose, /<r>/plan, /<r>/coord,
// /<r>/estop_state and /<r>/heartbeat, plus /central/heartbeat and
// /fleet/markers (the central's known walls), with the topics' own QoS
// presets (docs/DDS.md). Everything robot-framed is moved into "map" with
// the robot's T_i. It writes what it saw to DIR (t = CLOCK_REALTIME seconds
// at receipt):
//   plans.jsonl   {"t","robot","points":[[x,y],...]} when a robot's plan changed
//   coord.csv     t,robot,mode,king               when a robot's command changed
//   estops.csv    t,robot,active,latched,reasons,text on every estop_state sample
//   walls.jsonl   {"t","walls":[[x1,y1,x2,y2],...]} when the known walls changed
// and keeps a small live view for the launcher (progress, goal detection,
// readiness, fault measurements). The operator side writes /<r>/estop false
// (a reset request, docs/ONBOARD.md "E-stop") when asked.
//
// Threads: one WaitSet thread ("demo-observer") takes samples and writes
// the files; view() copies the live state under a mutex from any thread;
// requestReset() writes from the caller's thread (Cyclone writers are
// thread-safe).
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/msg/dds/participant.hpp"
#include "tools/demo/demo_config.hpp"

namespace pecman::demo {

struct RobotView {
  bool has_pose = false;
  core::Pose2 pose;               ///< newest pose, in "map"
  double pose_t = -1.0;           ///< receipt [CLOCK_REALTIME s]
  double first_plan_t = -1.0;     ///< first non-empty plan received
  double reached_t = -1.0;        ///< first pose within the goal tolerance
  std::uint64_t plans = 0;        ///< plan samples received
  std::uint64_t plan_changes = 0; ///< of those, different from the previous one
  std::uint64_t empty_plans = 0;  ///< "no path: stop"
  double plan_t = -1.0;           ///< receipt of the newest plan
  bool plan_empty = false;        ///< that plan is empty ("no path: stop")
  core::Vec2 plan_end{0.0, 0.0};  ///< last point of the newest non-empty plan ("map")
  bool estop_known = false;
  bool estop_active = true;
  bool estop_latched = false;     ///< text says "e-stop at" (not "waiting for inputs")
  std::uint32_t estop_reasons = 0;
  std::string estop_text;
  double estop_t = -1.0;          ///< receipt of the newest estop_state
  int estop_onsets = 0;           ///< transitions to latched seen on DDS
  double latched_t = -1.0;        ///< receipt of the newest transition to latched
  double robot_hb_t = -1.0;       ///< newest /<r>/heartbeat receipt
  int coord_mode = -1;
  core::Vec2 goal{0.0, 0.0};      ///< the goal reached_t refers to ("map")
};

struct ObserverView {
  std::vector<RobotView> robots;
  double central_hb_t = -1.0;     ///< newest OK/DEGRADED /central/heartbeat receipt
  int central_state = -1;
  int king = -1;                  ///< from the newest coord command, -1 none
  std::size_t known_walls = 0;
};

class Observer {
 public:
  static core::Result<std::unique_ptr<Observer>> create(const dds::ParticipantOptions& po, const DemoWorld& world,
                                                        const std::string& record_dir);
  ~Observer();
  core::Result<void> start();
  void stop();
  ObserverView view() const;
  /// /<robot>/estop false: a reset request (no-op on the robot if nothing is latched).
  core::Result<void> requestReset(std::size_t robot);
  /// /<robot>/goal_pose (frame "map"): a new goal for the central; goal
  /// detection (reached_t) restarts for it.
  core::Result<void> sendGoal(std::size_t robot, const core::Vec2& goal);

  struct Impl;

 private:
  explicit Observer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pecman::demo
