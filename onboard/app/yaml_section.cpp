#include "onboard/app/yaml_section.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pecman::onboard::app {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

YamlSection::YamlSection(std::optional<YAML::Node> node, std::string path, std::string source)
    : path_(std::move(path)), source_(std::move(source)) {
  if (!node || !node->IsDefined() || node->IsNull()) return;
  if (!node->IsMap()) {
    throw ConfigError(where(*node) + (path_.empty() ? std::string("document") : path_) +
                      ": expected a mapping (key: value lines)");
  }
  node_ = std::move(node);
}

std::string YamlSection::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlSection::where(const YAML::Node& n) const {
  const YAML::Mark m = n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
  if (m.is_null()) return source_ + ": ";
  return source_ + ":" + std::to_string(m.line + 1) + ": ";
}

void YamlSection::fail(const std::string& key, const std::string& what) const {
  std::string at = source_ + ": ";
  if (node_) {
    const YAML::Node& map = *node_;
    const YAML::Node n = map[key];
    at = where(n.IsDefined() ? n : map);
  }
  throw ConfigError(at + keyPath(key) + ": " + what);
}

std::string YamlSection::scalarText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsSequence()) return "[a list]";
  if (n.IsMap()) return "{a mapping}";
  return "null";
}

bool YamlSection::has(const std::string& key) const {
  if (!node_) return false;
  const YAML::Node& map = *node_;
  return map[key].IsDefined() && !map[key].IsNull();
}

std::optional<YAML::Node> YamlSection::get(const std::string& key) {
  used_.insert(key);
  if (!node_) return std::nullopt;
  const YAML::Node& map = *node_;  // const: operator[] must not insert
  const YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  return n;
}

YamlSection YamlSection::section(const std::string& key) {
  return YamlSection(get(key), keyPath(key), source_);
}

std::optional<double> YamlSection::optNumber(const std::string& key, double lo, double hi,
                                             const char* unit) {
  const auto got = get(key);
  if (!got) return std::nullopt;
  const YAML::Node& n = *got;
  const std::string range = "a number in [" + num(lo) + ", " + num(hi) +
                            "]" + (unit && *unit ? std::string(" ") + unit : std::string());
  if (!n.IsScalar()) fail(key, "expected " + range + ", got " + scalarText(n));
  const std::string s = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == s.c_str() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    fail(key, "expected " + range + ", got '" + s + "'");
  }
  return v;
}

double YamlSection::number(const std::string& key, double def, double lo, double hi,
                           const char* unit) {
  return optNumber(key, lo, hi, unit).value_or(def);
}

std::optional<std::int64_t> YamlSection::optInteger(const std::string& key, std::int64_t lo,
                                                    std::int64_t hi) {
  const auto got = get(key);
  if (!got) return std::nullopt;
  const YAML::Node& n = *got;
  const std::string range = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n.IsScalar()) fail(key, "expected " + range + ", got " + scalarText(n));
  const std::string s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 0);
  if (s.empty() || end == s.c_str() || *end != '\0' || errno != 0 || v < lo || v > hi) {
    fail(key, "expected " + range + ", got '" + s + "'");
  }
  return static_cast<std::int64_t>(v);
}

std::int64_t YamlSection::integer(const std::string& key, std::int64_t def, std::int64_t lo,
                                  std::int64_t hi) {
  return optInteger(key, lo, hi).value_or(def);
}

bool YamlSection::boolean(const std::string& key, bool def) {
  const auto got = get(key);
  if (!got) return def;
  const YAML::Node& n = *got;
  const std::string s = n.IsScalar() ? n.Scalar() : scalarText(n);
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(key, "expected true or false, got '" + s + "'");
}

std::string YamlSection::text(const std::string& key, const std::string& def) {
  const auto got = get(key);
  if (!got) return def;
  const YAML::Node& n = *got;
  if (!n.IsScalar()) fail(key, "expected a string, got " + scalarText(n));
  return n.Scalar();
}

std::string YamlSection::choice(const std::string& key, const std::string& def,
                                const std::vector<std::string>& choices) {
  const std::string v = text(key, def);
  std::string all;
  for (const auto& c : choices) {
    if (c == v) return v;
    all += (all.empty() ? "" : ", ") + c;
  }
  fail(key, "expected one of " + all + ", got '" + v + "'");
}

std::vector<std::string> YamlSection::list(const std::string& key,
                                           const std::vector<std::string>& def) {
  const auto got = get(key);
  if (!got) return def;
  const YAML::Node& n = *got;
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) fail(key, "expected a list of names, got " + scalarText(n));
  std::vector<std::string> out;
  for (const auto& e : n) {
    if (!e.IsScalar()) fail(key, "expected a list of names, got an element " + scalarText(e));
    out.push_back(e.Scalar());
  }
  return out;
}

void YamlSection::finish() const {
  if (!node_) return;
  for (const auto& kv : *node_) {
    const std::string k = kv.first.Scalar();
    if (used_.count(k) == 0) {
      std::string known;
      for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
      throw ConfigError(where(kv.first) + keyPath(k) + ": unknown key (known here: " + known + ")");
    }
  }
}

}  // namespace pecman::onboard::app
