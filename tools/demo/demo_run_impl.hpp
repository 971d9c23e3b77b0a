// Internal to demo_run*.cpp: the Run object (one demo run).
#pragma once

#include <cstdarg>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/demo/can_watch.hpp"
#include "tools/demo/child_process.hpp"
#include "tools/demo/demo_config.hpp"
#include "tools/demo/demo_metrics.hpp"
#include "tools/demo/observer.hpp"

namespace pecman::demo {

/// A progress line on stdout ("pecman-demo: ...").
void say(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

struct FaultState {
  FaultSpec spec;
  std::size_t robot = 0;
  bool fired = false, finished = false;
  double t_mono = -1.0, t_real = -1.0;
  std::vector<core::Vec2> pos_settled;  // kill-central: positions 0.5 s after the kill
  bool settled = false;
  double settle_at = -1.0;              // restart faults: monotonic time to take pos_settled
  nlohmann::json result;
};

class Run {
 public:
  explicit Run(const DemoOptions& o) : o_(o) {}
  ~Run() { cleanup(); }
  int exec();

 private:
  core::Result<void> setup();
  core::Result<void> startAll();
  core::Result<void> spawn(const std::string& name, std::vector<std::string> argv, int stage);
  core::Result<void> waitReady();
  /// Standing for traffic, nothing latched: a stop zone or a King-layer hold
  /// with a plan received after `since` [CLOCK_REALTIME s] to its goal, or
  /// an empty plan (no path for now) received after `since`.
  bool heldByTraffic(const RobotView& r, double since) const;
  std::string missingReadiness(const ObserverView& v, std::string* culprit) const;
  bool tick(double timeout_s);
  std::optional<int> step();
  bool checkExits();
  void fireFault(FaultState& f);
  void measureFault(FaultState& f, const ObserverView& v);
  void measureCentralKill(FaultState& f, const ObserverView& v, double age);
  bool terminalFaultsDone() const;
  void patrol(const ObserverView& v);
  void operatorResets(const ObserverView& v);
  void progress(const ObserverView& v, bool force);
  void sampleRss();
  int finish(int status);
  void cleanup();
  std::string bin(const std::string& name) const { return o_.bin_dir + "/" + name; }
  std::size_t childOf(const std::string& name) const { return children_.find(name); }

  DemoOptions o_;
  RunLayout l_;
  DemoWorld w_;
  ChildSet children_;
  std::unique_ptr<Observer> observer_;
  std::unique_ptr<CanWatch> can_;
  int sigfd_ = -1;
  bool interrupted_ = false;
  std::string failure_;
  double t_go_ = -1.0;          // monotonic: every robot had a plan
  double all_reached_at_ = -1.0;
  double last_progress_ = -1.0, last_rss_ = -1.0;
  std::vector<double> last_reset_;
  std::vector<FaultState> faults_;
  std::vector<int> legs_;           // patrol: goals reached per robot
  std::vector<double> republish_at_;  // patrol: monotonic times to re-send the current goals
  RunFacts facts_;
};

}  // namespace pecman::demo
