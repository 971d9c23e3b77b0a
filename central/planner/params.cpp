#include "central/planner/params.hpp"

#include <cmath>

namespace pecman::planner {

const char* toString(Strategy s) {
  switch (s) {
    case Strategy::kFullRebuild: return "full";
    case Strategy::kEager: return "eager";
    case Strategy::kLazyEager: return "lazy-eager";
    case Strategy::kSwift: return "swift";
  }
  return "?";
}

core::Result<Strategy> parseStrategy(const std::string& name) {
  if (name == "full") return Strategy::kFullRebuild;
  if (name == "eager") return Strategy::kEager;
  if (name == "lazy-eager") return Strategy::kLazyEager;
  if (name == "swift") return Strategy::kSwift;
  return core::makeError("unknown strategy '" + name +
                         "': expected one of full, eager, lazy-eager, swift");
}

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool nonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

core::Result<void> Params::validate() const {
  auto bad = [](const char* key, const char* what) {
    return core::makeError(std::string("planner parameter '") + key + "' " + what);
  };
  if (!positive(step)) return bad("step", "must be a positive number of metres");
  if (!nonNegative(clearance)) return bad("clearance", "must be >= 0 metres");
  if (!positive(gamma_factor)) return bad("gamma_factor", "must be > 0");
  if (iterations < 1 || iterations > 50'000'000) return bad("iterations", "must be in 1..5e7");
  if (!nonNegative(node_cell)) return bad("node_cell", "must be >= 0 (0 = step / 2)");
  if (!nonNegative(attach_radius)) return bad("attach_radius", "must be >= 0 (0 = 2 * step)");
  if (!nonNegative(rewire_min_gain) || rewire_min_gain > 1.0) return bad("rewire_min_gain", "must be in [0, 1]");
  if (!nonNegative(t_rh)) return bad("t_rh", "must be >= 0 seconds");
  if (!nonNegative(t_oh)) return bad("t_oh", "must be >= 0 seconds");
  if (!nonNegative(min_lrz)) return bad("min_lrz", "must be >= 0 metres");
  if (!positive(lsr_dynamic)) return bad("lsr_dynamic", "must be > 0 metres");
  if (fallback_samples < 0) return bad("fallback_samples", "must be >= 0");
  if (!positive(lsr_static)) return bad("lsr_static", "must be > 0 metres");
  if (!nonNegative(swift_radius)) return bad("swift_radius", "must be >= 0 metres");
  if (cascade_budget < 0) return bad("cascade_budget", "must be >= 0");
  return {};
}

}  // namespace pecman::planner
