#include "central/coord/params.hpp"

#include <cmath>
#include <string>

namespace pecman::coord {

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool nonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

core::Error bad(const char* key, const char* what, double got) {
  return core::makeError(std::string("coord parameter '") + key + "' " + what + ", got " +
                         std::to_string(got));
}
}  // namespace

core::Result<void> Params::validate() const {
  if (!positive(flee_radius)) return bad("flee_radius", "must be > 0 metres", flee_radius);
  if (!nonNegative(push_distance)) return bad("push_distance", "must be >= 0 metres", push_distance);
  if (!positive(scatter_step)) return bad("scatter_step", "must be > 0 metres", scatter_step);
  if (!nonNegative(contact_margin)) {
    return bad("contact_margin", "must be >= 0 metres", contact_margin);
  }
  if (!nonNegative(flee_margin)) return bad("flee_margin", "must be >= 0 metres", flee_margin);
  if (!positive(flee_step)) return bad("flee_step", "must be > 0 metres", flee_step);
  if (!positive(path_horizon)) return bad("path_horizon", "must be > 0 metres", path_horizon);
  if (!positive(lookahead)) return bad("lookahead", "must be > 0 metres", lookahead);
  if (!nonNegative(tie_tolerance)) return bad("tie_tolerance", "must be >= 0", tie_tolerance);
  if (max_chain < 1 || max_chain > 1024) return bad("max_chain", "must be in 1..1024", max_chain);
  if (inherit_rounds < 0 || inherit_rounds > 64) {
    return bad("inherit_rounds", "must be in 0..64", inherit_rounds);
  }
  if (!positive(standoff_radius)) return bad("standoff_radius", "must be > 0 metres", standoff_radius);
  if (!nonNegative(standoff_s)) return bad("standoff_s", "must be >= 0 seconds (0: off)", standoff_s);
  if (!positive(stall_speed)) return bad("stall_speed", "must be > 0 m/s", stall_speed);
  if (!positive(standoff_max_s)) return bad("standoff_max_s", "must be > 0 seconds", standoff_max_s);
  if (!std::isfinite(weights.criticality)) {
    return bad("weights.criticality", "must be finite", weights.criticality);
  }
  if (!std::isfinite(weights.distance)) return bad("weights.distance", "must be finite", weights.distance);
  if (!std::isfinite(weights.battery)) return bad("weights.battery", "must be finite", weights.battery);
  if (!std::isfinite(weights.health)) return bad("weights.health", "must be finite", weights.health);
  return {};
}

}  // namespace pecman::coord
