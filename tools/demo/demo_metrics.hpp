// metrics.json of a demo run: built from the processes' own outputs
// (pecman-world's world-summary.json, pecman-central's "planner totals"
// exit lines, pecman-onboard's "E-STOP:" log lines) and what the launcher
// observed (first plans, DDS e-stop states, process exits, RSS, faults).
// docs/DEMO.md "metrics.json" describes every key.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tools/demo/child_process.hpp"
#include "tools/demo/demo_config.hpp"
#include "tools/demo/observer.hpp"

namespace pecman::demo {

struct RssTrack {
  long first_kb = -1, max_kb = -1, last_kb = -1;
  int samples = 0;
};

/// Everything the launcher itself knows at the end of a run.
struct RunFacts {
  std::string end_reason;            ///< "all reached", "time limit", "interrupted", "process failed: ...", "start failed: ..."
  double fleet_start_real = -1.0;    ///< CLOCK_REALTIME when every robot had a plan
  double elapsed_s = 0.0;            ///< fleet start -> stop
  int resets_sent = 0;
  std::vector<int> resets_per_robot;
  nlohmann::json faults = nlohmann::json::array();
  std::vector<RssTrack> rss;         ///< per child (ChildSet index)
  std::vector<int> patrol_legs;      ///< --patrol: goals reached per robot
  ObserverView view;
};

/// Counts "E-STOP:" lines per reason name in an onboard log.
nlohmann::json onboardEstops(const std::string& log_path);
/// Sums "<robot>: planner totals: ..." lines of a central log (every incarnation).
nlohmann::json centralTotals(const std::string& log_path, const std::vector<DemoRobot>& robots);

nlohmann::json buildMetrics(const DemoOptions& o, const DemoWorld& w, const RunLayout& l, const ChildSet& children,
                            const RunFacts& f);

}  // namespace pecman::demo
