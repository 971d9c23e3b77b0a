#include "central/fleet/config.hpp"

#include <cmath>
#include <set>

#include "central/fleet/yaml_reader.hpp"
#include "central/planner/tree_grid.hpp"
#include "shared/core/wall_map_grid.hpp"
#include "shared/core/walls_io.hpp"
#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"
#include "shared/infra/yaml_document.hpp"

namespace pecman::fleet {
namespace {

using detail::Reader;
using core::Result;

/// The first error of several reads (all of them are evaluated).
Result<void> firstError(std::initializer_list<Result<void>> rs) {
  for (const auto& r : rs) {
    if (!r) return r.error();
  }
  return {};
}

Result<void> readPlanner(const Reader& r, planner::Params& p) {
  if (auto k = r.expectKeys({"step", "clearance", "gamma_factor", "iterations", "node_cell",
                             "attach_radius", "t_rh", "t_oh", "min_lrz", "lsr_dynamic",
                             "fallback_samples", "lsr_static", "swift_radius", "cascade_budget"});
      !k) {
    return k;
  }
  std::int64_t it = p.iterations, fb = p.fallback_samples, cb = p.cascade_budget;
  if (auto e = firstError({r.number("step", p.step), r.number("clearance", p.clearance),
                           r.number("gamma_factor", p.gamma_factor), r.integer("iterations", 1, 10'000'000, it),
                           r.number("node_cell", p.node_cell), r.number("attach_radius", p.attach_radius),
                           r.number("t_rh", p.t_rh), r.number("t_oh", p.t_oh), r.number("min_lrz", p.min_lrz),
                           r.number("lsr_dynamic", p.lsr_dynamic), r.integer("fallback_samples", 0, 1'000'000, fb),
                           r.number("lsr_static", p.lsr_static), r.number("swift_radius", p.swift_radius),
                           r.integer("cascade_budget", 0, 1'000'000, cb)});
      !e) {
    return e;
  }
  p.iterations = static_cast<int>(it);
  p.fallback_samples = static_cast<int>(fb);
  p.cascade_budget = static_cast<int>(cb);
  return {};
}

Result<void> readPlanning(const Reader& r, FleetConfig& c) {
  if (auto k = r.expectKeys({"frame", "bounds", "wall_cell", "max_grid_mb", "mode", "strategy",
                             "seed", "goal_tolerance", "planner"});
      !k) {
    return k;
  }
  std::string mode = toString(c.mode), strategy = planner::toString(c.planner.strategy);
  std::int64_t seed = static_cast<std::int64_t>(c.seed);
  if (auto e = firstError({r.string("frame", c.planning_frame), r.number("wall_cell", c.wall_cell),
                           r.number("max_grid_mb", c.max_grid_mb), r.string("mode", mode),
                           r.string("strategy", strategy), r.integer("seed", 0, INT64_MAX, seed),
                           r.number("goal_tolerance", c.goal_tolerance)});
      !e) {
    return e;
  }
  c.seed = static_cast<std::uint64_t>(seed);
  if (mode == "shared") {
    c.mode = MapMode::kShared;
  } else if (mode == "independent") {
    c.mode = MapMode::kIndependent;
  } else {
    return r.keyError("mode", "expected 'shared' or 'independent', got '" + mode + "'");
  }
  auto st = planner::parseStrategy(strategy);
  if (!st) return r.keyError("strategy", st.error().message);
  if (r.has("bounds")) {
    const Reader b = r.child("bounds");
    if (!b.isSequence() || b.size() != 4) return b.error("expected [xmin, ymin, xmax, ymax]");
    double v[4];
    for (std::size_t i = 0; i < 4; ++i) {
      auto n = b.at(i).asNumber();
      if (!n) return n.error();
      v[i] = *n;
    }
    if (!(v[2] > v[0]) || !(v[3] > v[1])) return b.error("expected xmax > xmin and ymax > ymin");
    c.bounds = core::Box{core::Vec2(v[0], v[1]), core::Vec2(v[2], v[3])};
  }
  if (r.has("planner")) {
    if (auto e = readPlanner(r.child("planner"), c.planner); !e) return e;
  }
  c.planner.strategy = *st;  // after the planner block: `strategy` is the one key for it
  return {};
}

Result<void> readCoord(const Reader& r, FleetConfig& c) {
  if (auto k = r.expectKeys({"enabled", "flee_radius", "push_distance", "scatter_step", "contact_margin",
                             "flee_margin", "flee_step", "path_horizon", "lookahead", "tie_tolerance",
                             "max_chain", "inherit_rounds", "seed", "weights"});
      !k) {
    return k;
  }
  coord::Params& p = c.coord;
  std::int64_t chain = p.max_chain, rounds = p.inherit_rounds, seed = static_cast<std::int64_t>(p.seed);
  if (auto e = firstError({r.boolean("enabled", c.coord_enabled), r.number("flee_radius", p.flee_radius),
                           r.number("push_distance", p.push_distance), r.number("scatter_step", p.scatter_step),
                           r.number("contact_margin", p.contact_margin), r.number("flee_margin", p.flee_margin),
                           r.number("flee_step", p.flee_step), r.number("path_horizon", p.path_horizon),
                           r.number("lookahead", p.lookahead), r.number("tie_tolerance", p.tie_tolerance),
                           r.integer("max_chain", 1, 1024, chain), r.integer("inherit_rounds", 0, 64, rounds),
                           r.integer("seed", 0, INT64_MAX, seed)});
      !e) {
    return e;
  }
  p.max_chain = static_cast<int>(chain);
  p.inherit_rounds = static_cast<int>(rounds);
  p.seed = static_cast<std::uint64_t>(seed);
  if (r.has("weights")) {
    const Reader w = r.child("weights");
    if (auto k = w.expectKeys({"criticality", "distance", "battery", "health"}); !k) return k;
    if (auto e = firstError({w.number("criticality", p.weights.criticality),
                             w.number("distance", p.weights.distance), w.number("battery", p.weights.battery),
                             w.number("health", p.weights.health)});
        !e) {
      return e;
    }
  }
  return {};
}

Result<void> readRobot(const Reader& r, RobotConfig& rc) {
  if (auto k = r.expectKeys({"name", "transform", "goal", "criticality"}); !k) return k;
  if (!r.has("name")) return r.keyError("name", "required (e.g. robot1)");
  if (auto e = firstError({r.string("name", rc.name), r.number("criticality", rc.criticality)}); !e) return e;
  if (r.has("transform")) {
    const Reader t = r.child("transform");
    if (auto k = t.expectKeys({"x", "y", "yaw"}); !k) return k;
    if (auto e = firstError({t.number("x", rc.transform.x), t.number("y", rc.transform.y),
                             t.number("yaw", rc.transform.yaw)});
        !e) {
      return e;
    }
  }
  if (r.has("goal")) {
    const Reader g = r.child("goal");
    if (!g.isSequence() || g.size() != 2) return g.error("expected [x, y] in the planning frame");
    auto x = g.at(0).asNumber();
    if (!x) return x.error();
    auto y = g.at(1).asNumber();
    if (!y) return y.error();
    rc.goal = core::Vec2(*x, *y);
  }
  return {};
}

Result<void> readScalars(const Reader& root, FleetConfig& c) {
  if (root.has("robot")) {
    const Reader r = root.child("robot");
    if (auto k = r.expectKeys({"radius", "max_speed"}); !k) return k;
    if (auto e = firstError({r.number("radius", c.robot_radius), r.number("max_speed", c.robot_max_speed)}); !e) {
      return e;
    }
  }
  if (root.has("rates")) {
    const Reader r = root.child("rates");
    if (auto k = r.expectKeys({"control_hz", "heartbeat_hz", "markers_hz", "plan_republish_s"}); !k) return k;
    if (auto e = firstError({r.number("control_hz", c.rates.control_hz), r.number("heartbeat_hz", c.rates.heartbeat_hz),
                             r.number("markers_hz", c.rates.markers_hz),
                             r.number("plan_republish_s", c.rates.plan_republish_s)});
        !e) {
      return e;
    }
  }
  if (root.has("timeouts")) {
    const Reader r = root.child("timeouts");
    if (auto k = r.expectKeys({"pose_lost_s", "lost_obstacle_s", "stuck_s"}); !k) return k;
    if (auto e = firstError({r.number("pose_lost_s", c.timeouts.pose_lost_s),
                             r.number("lost_obstacle_s", c.timeouts.lost_obstacle_s),
                             r.number("stuck_s", c.timeouts.stuck_s)});
        !e) {
      return e;
    }
  }
  if (root.has("ingest")) {
    const Reader r = root.child("ingest");
    if (auto k = r.expectKeys({"tolerance", "min_segment_length", "occupied_above", "closing_cells",
                               "unknown_is_wall", "max_grid_cells", "max_deltas"});
        !k) {
      return k;
    }
    mapping::ExtractParams& x = c.ingest.extract;
    std::int64_t closing = x.closing_cells, cells = static_cast<std::int64_t>(c.ingest.max_grid_cells),
                 deltas = static_cast<std::int64_t>(c.ingest.max_deltas);
    if (auto e = firstError({r.number("tolerance", x.tolerance), r.number("min_segment_length", x.min_segment_length),
                             r.number("occupied_above", x.occupied_above), r.integer("closing_cells", 0, 64, closing),
                             r.boolean("unknown_is_wall", x.unknown_is_wall),
                             r.integer("max_grid_cells", 1, std::int64_t{1} << 28, cells),
                             r.integer("max_deltas", 1, std::int64_t{1} << 30, deltas)});
        !e) {
      return e;
    }
    x.closing_cells = static_cast<int>(closing);
    c.ingest.max_grid_cells = static_cast<std::uint64_t>(cells);
    c.ingest.max_deltas = static_cast<std::uint64_t>(deltas);
  }
  if (root.has("threads")) {
    const Reader r = root.child("threads");
    if (auto k = r.expectKeys({"planner_workers", "max_threads"}); !k) return k;
    std::int64_t w = c.threads.planner_workers, m = c.threads.max_threads;
    if (auto e = firstError({r.integer("planner_workers", 0, 256, w), r.integer("max_threads", 1, 1024, m)}); !e) {
      return e;
    }
    c.threads.planner_workers = static_cast<int>(w);
    c.threads.max_threads = static_cast<int>(m);
  }
  return {};
}

// dds.security: file paths (relative ones against the config file's directory).
Result<void> readSecurity(const Reader& r, FleetConfig& c) {
  if (auto k = r.expectKeys({"enclave", "identity_ca", "identity_cert", "private_key", "permissions_ca",
                             "governance", "permissions"});
      !k) {
    return k;
  }
  dds::SecurityFiles f;
  for (std::size_t i = 0; i < dds::kSecurityConfigKeys.size(); ++i) {
    if (auto e = r.string(dds::kSecurityConfigKeys[i], dds::securityField(f, i)); !e) return e;
  }
  const auto slash = c.source.rfind('/');
  if (slash != std::string::npos) f.base_dir = c.source.substr(0, slash + 1);
  c.dds_security = std::move(f);
  return {};
}

Result<void> readSections(const Reader& root, FleetConfig& c) {
  if (auto k = root.expectKeys({"log_level", "dds", "planning", "robot", "rates", "timeouts", "ingest", "coord",
                                "threads", "robots"});
      !k) {
    return k;
  }
  if (auto e = root.string("log_level", c.log_level); !e) return e;
  if (root.has("dds")) {
    const Reader d = root.child("dds");
    if (auto k = d.expectKeys({"domain_id", "config", "security"}); !k) return k;
    std::int64_t id = -1;
    if (auto e = firstError({d.integer("domain_id", 0, 232, id), d.string("config", c.dds_config)}); !e) return e;
    if (id >= 0) c.dds_domain = static_cast<std::uint32_t>(id);
    if (d.has("security")) {
      if (auto e = readSecurity(d.child("security"), c); !e) return e;
    }
  }
  if (root.has("planning")) {
    if (auto e = readPlanning(root.child("planning"), c); !e) return e;
  }
  if (auto e = readScalars(root, c); !e) return e;
  if (root.has("coord")) {
    if (auto e = readCoord(root.child("coord"), c); !e) return e;
  }
  if (!root.has("robots")) return root.keyError("robots", "required: a list of robots (name, transform, goal)");
  const Reader rs = root.child("robots");
  if (!rs.isSequence() || rs.size() == 0) return rs.error("expected a non-empty list of robots");
  c.robots.resize(rs.size());
  for (std::size_t i = 0; i < rs.size(); ++i) {
    if (auto e = readRobot(rs.at(i), c.robots[i]); !e) return e;
  }
  return {};
}

bool validRosName(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char ch : s) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') return false;
  }
  return true;
}

core::Error keyErr(const FleetConfig& c, const std::string& key, const std::string& what) {
  return core::makeError(c.source + ": key '" + key + "': " + what);
}

}  // namespace

const char* toString(MapMode m) { return m == MapMode::kShared ? "shared" : "independent"; }

double gridBytes(const FleetConfig& c) {
  // An empty wall-index cell is one std::vector; a node-grid cell one vector
  // plus its flag and mark bytes (planner/tree.hpp).
  constexpr double kWallCellBytes = sizeof(std::vector<std::uint32_t>);
  constexpr double kTreeCellBytes = sizeof(std::vector<std::uint32_t>) + 5.0;
  const double walls =
      static_cast<double>(core::wallMapGridCells(c.bounds, c.wall_cell)) * kWallCellBytes;
  const double tree =
      static_cast<double>(planner::treeGridCells(c.bounds, c.planner.nodeCell())) * kTreeCellBytes;
  const double n = static_cast<double>(c.robots.size());
  return walls * (2.0 + 3.0 * n) + tree * n;
}

int FleetConfig::robotIndex(std::string_view name) const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// Coordinates and cells the server can represent (as the world and the walls
// format: |x|, |y| <= 1e6 m, extents <= 1e5 m), and grids that fit
// planning.max_grid_mb.
Result<void> validateGeometry(const FleetConfig& c) {
  const core::Box& b = c.bounds;
  for (const double v : {b.min.x(), b.min.y(), b.max.x(), b.max.y()}) {
    if (!(std::abs(v) <= core::kMaxMapOrigin)) {
      return keyErr(c, "planning.bounds",
                    "expected coordinates within +-1e6 m, got " + std::to_string(v));
    }
  }
  if (!(b.width() <= core::kMaxMapExtent) || !(b.height() <= core::kMaxMapExtent)) {
    return keyErr(c, "planning.bounds", "expected a width and height of at most 100000 m");
  }
  if (!(c.wall_cell >= 0.01 && c.wall_cell <= 1000.0)) {
    return keyErr(c, "planning.wall_cell",
                  "expected metres in [0.01, 1000], got " + std::to_string(c.wall_cell));
  }
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const core::Pose2& t = c.robots[i].transform;
    const std::string key = "robots[" + std::to_string(i) + "].transform.";
    if (!(std::abs(t.x) <= core::kMaxMapOrigin))
      return keyErr(c, key + "x", "expected metres within +-1e6");
    if (!(std::abs(t.y) <= core::kMaxMapOrigin))
      return keyErr(c, key + "y", "expected metres within +-1e6");
    if (!(std::abs(t.yaw) <= 100.0)) return keyErr(c, key + "yaw", "expected radians within +-100");
  }
  if (!(c.max_grid_mb > 0.0 && c.max_grid_mb <= 1.0e6)) {
    return keyErr(c, "planning.max_grid_mb", "expected MiB in (0, 1e6]");
  }
  const double mb = gridBytes(c) / (1024.0 * 1024.0);
  if (mb > c.max_grid_mb) {
    const std::size_t n = c.robots.size();
    return keyErr(c, "planning.max_grid_mb",
                  "the grids for " + std::to_string(n) + (n == 1 ? " robot" : " robots") +
                      " need " + std::to_string(static_cast<long long>(std::ceil(mb))) +
                      " MiB, more than " + std::to_string(static_cast<long long>(c.max_grid_mb)) +
                      "; use smaller planning.bounds, a coarser planning.wall_cell or "
                      "planner.node_cell, or raise planning.max_grid_mb");
  }
  return {};
}

}  // namespace

Result<void> validate(const FleetConfig& c) {
  auto positive = [&](double v, const char* key) -> Result<void> {
    if (!std::isfinite(v) || v <= 0.0) return keyErr(c, key, "expected a positive number, got " + std::to_string(v));
    return {};
  };
  if (auto e = firstError({positive(c.wall_cell, "planning.wall_cell"),
                           positive(c.goal_tolerance, "planning.goal_tolerance"),
                           positive(c.robot_radius, "robot.radius"), positive(c.robot_max_speed, "robot.max_speed"),
                           positive(c.rates.control_hz, "rates.control_hz"),
                           positive(c.rates.heartbeat_hz, "rates.heartbeat_hz"),
                           positive(c.rates.plan_republish_s, "rates.plan_republish_s"),
                           positive(c.timeouts.pose_lost_s, "timeouts.pose_lost_s"),
                           positive(c.timeouts.stuck_s, "timeouts.stuck_s")});
      !e) {
    return e;
  }
  if (!(c.rates.markers_hz >= 0.0)) return keyErr(c, "rates.markers_hz", "expected >= 0 (0 = off)");
  if (!(c.timeouts.lost_obstacle_s >= 0.0)) return keyErr(c, "timeouts.lost_obstacle_s", "expected >= 0");
  if (c.rates.control_hz > 1000.0) return keyErr(c, "rates.control_hz", "expected at most 1000");
  if (c.planning_frame.empty() || c.planning_frame[0] == '/') {
    return keyErr(c, "planning.frame", "expected a tf frame name without a leading '/'");
  }
  if (auto p = c.planner.validate(); !p) return keyErr(c, "planning.planner", p.error().message);
  if (auto p = c.coord.validate(); !p) return keyErr(c, "coord", p.error().message);
  mapping::ExtractParams x = c.ingest.extract;
  if (auto p = x.validate(); !p) return keyErr(c, "ingest", p.error().message);
  if (c.robots.empty()) return keyErr(c, "robots", "expected at least one robot");
  if (auto g = validateGeometry(c); !g) return g;
  std::set<std::string> names;
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const RobotConfig& r = c.robots[i];
    const std::string key = "robots[" + std::to_string(i) + "]";
    if (!validRosName(r.name)) {
      return keyErr(c, key + ".name", "expected a ROS name (letter, then letters, digits, '_'), got '" + r.name + "'");
    }
    if (!names.insert(r.name).second) return keyErr(c, key + ".name", "duplicate robot name '" + r.name + "'");
    if (r.goal && !c.bounds.contains(*r.goal)) {
      return keyErr(c, key + ".goal", "lies outside planning.bounds");
    }
  }
  const int planners = c.threads.planner_workers == 0 ? static_cast<int>(c.robots.size())
                                                      : std::min<int>(c.threads.planner_workers,
                                                                      static_cast<int>(c.robots.size()));
  const int total = planners + 4;  // + dds-rx, ingest, coord, heartbeat (server_threads.hpp)
  if (total > c.threads.max_threads) {
    return keyErr(c, "threads.max_threads",
                  "the thread table needs " + std::to_string(total) + " threads (" + std::to_string(planners) +
                      " planners + 4), more than " + std::to_string(c.threads.max_threads) +
                      "; set threads.planner_workers");
  }
  return {};
}

Result<FleetConfig> parseConfig(std::string_view yaml, std::string_view source) {
  FleetConfig c;
  c.source = std::string(source);
  auto root = infra::parseYaml(yaml, source);  // duplicate keys refused here
  if (!root) return root.error();
  if (!root->root().isMap())
    return core::makeError(infra::printable(c.source) +
                           ": expected a YAML mapping at the top level");
  if (auto e = readSections(Reader(root->root(), "", c.source), c); !e)
    return infra::printableError(e.error());
  if (auto e = validate(c); !e) return infra::printableError(e.error());
  return c;
}

Result<FleetConfig> loadConfig(const std::string& path) {
  // Regular files only, at most 1 MiB: a FIFO or /dev/zero is refused, never read.
  auto text = infra::readRegularFile(path, infra::kMaxConfigBytes);
  if (!text) return text.error();
  return parseConfig(*text, path);
}

}  // namespace pecman::fleet
