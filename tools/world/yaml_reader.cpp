#include "tools/world/yaml_reader.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace pecman::world {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool parseDouble(std::string s, double& out) {
  if (!s.empty() && s.front() == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, out);
  return !s.empty() && ec == std::errc() && p == end && std::isfinite(out);
}

bool parseInt(std::string s, long long& out) {
  if (!s.empty() && s.front() == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, out);
  return !s.empty() && ec == std::errc() && p == end;
}

}  // namespace

YamlReader::YamlReader(const YAML::Node& node, std::string path, std::string source, int fallback_line)
    : node_(node), path_(std::move(path)), source_(std::move(source)), line_(fallback_line) {
  if (node_.IsDefined() && !node_.IsNull() && node_.Mark().line >= 0) line_ = node_.Mark().line + 1;
  if (!node_.IsMap()) {
    std::ostringstream os;
    os << source_ << ":" << line_ << ": " << (path_.empty() ? "document" : path_)
       << ": expected a mapping of keys";
    throw ConfigError(os.str());
  }
}

std::string YamlReader::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int YamlReader::lineOf(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key && it->first.Mark().line >= 0) {
      return it->first.Mark().line + 1;
    }
  }
  return line_;
}

void YamlReader::fail(const std::string& key, const std::string& what) const {
  std::ostringstream os;
  os << source_ << ":" << lineOf(key) << ": " << keyPath(key) << ": " << what;
  throw ConfigError(os.str());
}

YAML::Node YamlReader::get(const std::string& key) {
  asked_.insert(key);
  const YAML::Node& n = node_;  // const access never inserts
  return n[key];
}

bool YamlReader::has(const std::string& key) {
  const YAML::Node v = get(key);
  return v.IsDefined() && !v.IsNull();
}

std::string YamlReader::scalar(const std::string& key, const YAML::Node& v, const char* expected) const {
  if (!v.IsScalar()) fail(key, std::string("expected ") + expected + ", got a " + (v.IsMap() ? "mapping" : "list"));
  return v.Scalar();
}

std::optional<double> YamlReader::optNumber(const std::string& key, double min, double max) {
  const YAML::Node v = get(key);
  if (!v.IsDefined() || v.IsNull()) return std::nullopt;
  const std::string s = scalar(key, v, "a number");
  double d = 0.0;
  if (!parseDouble(s, d)) fail(key, "expected a number, got '" + s + "'");
  if (d < min || d > max) fail(key, "expected a value in [" + fmt(min) + ", " + fmt(max) + "], got " + s);
  return d;
}

double YamlReader::number(const std::string& key, double fallback, double min, double max) {
  return optNumber(key, min, max).value_or(fallback);
}

std::optional<long long> YamlReader::optInteger(const std::string& key, long long min, long long max) {
  const YAML::Node v = get(key);
  if (!v.IsDefined() || v.IsNull()) return std::nullopt;
  const std::string s = scalar(key, v, "a whole number");
  long long i = 0;
  if (!parseInt(s, i)) fail(key, "expected a whole number, got '" + s + "'");
  if (i < min || i > max) {
    fail(key, "expected a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + s);
  }
  return i;
}

long long YamlReader::integer(const std::string& key, long long fallback, long long min, long long max) {
  return optInteger(key, min, max).value_or(fallback);
}

std::uint64_t YamlReader::seed(const std::string& key, std::uint64_t fallback) {
  const YAML::Node v = get(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  const std::string s = scalar(key, v, "a seed (whole number >= 0)");
  std::uint64_t u = 0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, u);
  if (s.empty() || ec != std::errc() || p != end) fail(key, "expected a seed (whole number >= 0), got '" + s + "'");
  return u;
}

bool YamlReader::boolean(const std::string& key, bool fallback) {
  const YAML::Node v = get(key);
  if (!v.IsDefined() || v.IsNull()) return fallback;
  const std::string s = scalar(key, v, "true or false");
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  fail(key, "expected true or false, got '" + s + "'");
}

std::optional<std::string> YamlReader::optText(const std::string& key) {
  const YAML::Node v = get(key);
  if (!v.IsDefined() || v.IsNull()) return std::nullopt;
  return scalar(key, v, "text");
}

std::string YamlReader::text(const std::string& key, const std::string& fallback) {
  return optText(key).value_or(fallback);
}

std::string YamlReader::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) {
  const std::string s = text(key, fallback);
  std::string list;
  for (const auto& c : choices) {
    if (c == s) return s;
    list += (list.empty() ? "" : ", ") + c;
  }
  fail(key, "expected one of " + list + ", got '" + s + "'");
}

std::optional<YamlReader> YamlReader::map(const std::string& key) {
  const YAML::Node v = get(key);
  if (!v.IsDefined() || v.IsNull()) return std::nullopt;
  if (!v.IsMap()) fail(key, "expected a mapping of keys");
  return YamlReader(v, keyPath(key), source_, lineOf(key));
}

std::vector<YamlReader> YamlReader::list(const std::string& key, bool required) {
  const YAML::Node v = get(key);
  std::vector<YamlReader> out;
  if (!v.IsDefined() || v.IsNull()) {
    if (required) fail(key, "missing (expected a list)");
    return out;
  }
  if (!v.IsSequence()) fail(key, "expected a list ('- ...' items)");
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = keyPath(key) + "[" + std::to_string(i) + "]";
    if (!v[i].IsMap()) {
      std::ostringstream os;
      os << source_ << ":" << (v[i].Mark().line + 1) << ": " << p << ": expected a mapping of keys";
      throw ConfigError(os.str());
    }
    out.emplace_back(v[i], p, source_, lineOf(key));
  }
  return out;
}

void YamlReader::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (asked_.count(k)) continue;
    std::string known;
    for (const auto& a : asked_) known += (known.empty() ? "" : ", ") + a;
    fail(k, "unknown key (known keys here: " + known + ")");
  }
}

}  // namespace pecman::world
