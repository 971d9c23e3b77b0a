#include "tools/world/yaml_reader.hpp"

#include <cmath>
#include <sstream>

#include "shared/infra/yaml_scalar.hpp"

namespace pecman::world {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool parseDouble(const std::string& s, double& out) {
  const auto v = infra::yamlNumber(s);
  if (!v || !std::isfinite(*v)) return false;
  out = *v;
  return true;
}

bool parseInt(const std::string& s, long long& out) {
  const auto v = infra::yamlInteger(s);
  if (!v) return false;
  out = *v;
  return true;
}

}  // namespace

YamlReader::YamlReader(const infra::YamlNode& node, std::string path, std::string source, int fallback_line)
    : node_(node), path_(std::move(path)), source_(std::move(source)), line_(fallback_line) {
  if (!node_.isNull() && node_.line() > 0) line_ = node_.line();
  if (!node_.isMap()) {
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
  const infra::YamlNode k = node_.findKey(key);
  return k.line() > 0 ? k.line() : line_;
}

void YamlReader::fail(const std::string& key, const std::string& what) const {
  std::ostringstream os;
  os << source_ << ":" << lineOf(key) << ": " << keyPath(key) << ": " << what;
  throw ConfigError(os.str());
}

infra::YamlNode YamlReader::get(const std::string& key) {
  asked_.insert(key);
  return node_.find(key);
}

bool YamlReader::has(const std::string& key) {
  return !get(key).isNull();
}

std::string YamlReader::scalar(const std::string& key, const infra::YamlNode& v, const char* expected) const {
  if (!v.isScalar()) fail(key, std::string("expected ") + expected + ", got a " + (v.isMap() ? "mapping" : "list"));
  return v.text();
}

std::optional<double> YamlReader::optNumber(const std::string& key, double min, double max) {
  const infra::YamlNode v = get(key);
  if (v.isNull()) return std::nullopt;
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
  const infra::YamlNode v = get(key);
  if (v.isNull()) return std::nullopt;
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
  const infra::YamlNode v = get(key);
  if (v.isNull()) return fallback;
  const std::string s = scalar(key, v, "a seed (whole number >= 0)");
  const auto u = infra::yamlUnsigned(s);
  if (!u) fail(key, "expected a seed (whole number >= 0), got '" + s + "'");
  return *u;
}

bool YamlReader::boolean(const std::string& key, bool fallback) {
  const infra::YamlNode v = get(key);
  if (v.isNull()) return fallback;
  const std::string s = scalar(key, v, "true or false");
  if (const auto b = infra::yamlBool(s)) return *b;
  fail(key, "expected true or false, got '" + s + "'");
}

std::optional<std::string> YamlReader::optText(const std::string& key) {
  const infra::YamlNode v = get(key);
  if (v.isNull()) return std::nullopt;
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
  const infra::YamlNode v = get(key);
  if (v.isNull()) return std::nullopt;
  if (!v.isMap()) fail(key, "expected a mapping of keys");
  return YamlReader(v, keyPath(key), source_, lineOf(key));
}

std::vector<YamlReader> YamlReader::list(const std::string& key, bool required) {
  const infra::YamlNode v = get(key);
  std::vector<YamlReader> out;
  if (v.isNull()) {
    if (required) fail(key, "missing (expected a list)");
    return out;
  }
  if (!v.isSequence()) fail(key, "expected a list ('- ...' items)");
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = keyPath(key) + "[" + std::to_string(i) + "]";
    const infra::YamlNode item = v.item(i);
    if (!item.isMap()) {
      std::ostringstream os;
      os << source_ << ":" << item.line() << ": " << p << ": expected a mapping of keys";
      throw ConfigError(os.str());
    }
    out.emplace_back(item, p, source_, lineOf(key));
  }
  return out;
}

void YamlReader::finish() const {
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const infra::YamlNode key = node_.key(i);
    const std::string k = key.isScalar() ? key.text() : std::string("?");
    if (asked_.count(k)) continue;
    std::string known;
    for (const auto& a : asked_) known += (known.empty() ? "" : ", ") + a;
    fail(k, "unknown key (known keys here: " + known + ")");
  }
}

}  // namespace pecman::world
