#include "central/fleet/goal_state.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"
#include "shared/infra/yaml_document.hpp"
#include "shared/infra/yaml_scalar.hpp"

namespace pecman::fleet {

namespace {

constexpr std::size_t kMaxStateBytes = std::size_t{1} << 20;

std::string at(std::string_view source, const infra::YamlNode& n) {
  return std::string(source) + ":" + std::to_string(n.line()) + ": ";
}

}  // namespace

core::Result<std::vector<std::optional<core::Vec2>>> parseGoalState(std::string_view text, std::string_view source,
                                                                    const FleetConfig& config) {
  auto doc = infra::parseYaml(text, source, kMaxStateBytes);
  if (!doc) return doc.error();
  const infra::YamlNode goals = doc->root().find("goals");
  if (!doc->root().isMap() || !goals.isMap()) {
    return core::makeError(std::string(source) + ": expected a mapping 'goals: {robot: [x, y], ...}'");
  }
  std::vector<std::optional<core::Vec2>> out(config.robots.size());
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const infra::YamlNode key = goals.key(k), v = goals.value(k);
    const int i = config.robotIndex(key.text());
    if (i < 0) {
      return core::makeError(at(source, key) + "robot '" + infra::printable(key.text()) + "' is not in the config");
    }
    const auto x = infra::yamlNumber(v.item(0).text()), y = infra::yamlNumber(v.item(1).text());
    if (!v.isSequence() || v.size() != 2 || !x || !y || !std::isfinite(*x) || !std::isfinite(*y)) {
      return core::makeError(at(source, v) + key.text() + ": expected [x, y] (finite numbers)");
    }
    if (out[static_cast<std::size_t>(i)]) return core::makeError(at(source, key) + key.text() + ": given twice");
    out[static_cast<std::size_t>(i)] = core::Vec2(*x, *y);
  }
  return out;
}

std::string formatGoalState(const std::vector<std::optional<core::Vec2>>& goals, const FleetConfig& config) {
  std::string s = "# pecman-central goal state (written by the server; safe to delete)\ngoals:";
  bool any = false;
  for (std::size_t i = 0; i < goals.size() && i < config.robots.size(); ++i) {
    if (!goals[i]) continue;
    char xy[96];
    std::snprintf(xy, sizeof xy, ": [%.17g, %.17g]", goals[i]->x(), goals[i]->y());
    s += "\n  " + config.robots[i].name + xy;
    any = true;
  }
  return s + (any ? "\n" : " {}\n");
}

int applyGoalState(const std::string& path, FleetConfig& config, std::string* warning) {
  struct stat st{};
  if (::lstat(path.c_str(), &st) != 0 && errno == ENOENT) return 0;  // first start
  const auto refuse = [&](const core::Error& e) {
    if (warning) *warning = e.message + "; starting from the config's goals";
    return 0;
  };
  auto text = infra::readRegularFile(path, kMaxStateBytes);
  if (!text) return refuse(text.error());
  auto goals = parseGoalState(*text, path, config);
  if (!goals) return refuse(goals.error());
  int n = 0;
  for (std::size_t i = 0; i < goals->size(); ++i) {
    if (!(*goals)[i]) continue;
    config.robots[i].goal = (*goals)[i];
    ++n;
  }
  return n;
}

core::Result<void> GoalStateFile::save(const std::vector<std::optional<core::Vec2>>& goals, const FleetConfig& config) {
  const std::string text = formatGoalState(goals, config);
  std::lock_guard lock(mu_);
  const std::string tmp = path_ + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) return core::makeError(tmp + ": cannot write: " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) return core::makeError(tmp + ": write failed: " + std::strerror(errno));
  if (std::rename(tmp.c_str(), path_.c_str()) != 0) {
    return core::makeError(path_ + ": cannot replace: " + std::strerror(errno));
  }
  return {};
}

}  // namespace pecman::fleet
