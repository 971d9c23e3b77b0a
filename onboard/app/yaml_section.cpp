#include "onboard/app/yaml_section.hpp"

#include <cmath>
#include <cstdio>

#include "shared/infra/yaml_scalar.hpp"

namespace pecman::onboard::app {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

YamlSection::YamlSection(infra::YamlNode node, std::string path, std::string source)
    : path_(std::move(path)), source_(std::move(source)) {
  if (node.isNull()) return;
  if (!node.isMap()) {
    throw ConfigError(where(node) + (path_.empty() ? std::string("document") : path_) +
                      ": expected a mapping (key: value lines)");
  }
  node_ = node;
}

std::string YamlSection::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlSection::where(const infra::YamlNode& n) const {
  if (n.line() <= 0) return source_ + ": ";
  return source_ + ":" + std::to_string(n.line()) + ": ";
}

void YamlSection::fail(const std::string& key, const std::string& what) const {
  std::string at = source_ + ": ";
  if (node_.exists()) {
    const infra::YamlNode n = node_.find(key);
    at = where(n.exists() ? n : node_);
  }
  throw ConfigError(at + keyPath(key) + ": " + what);
}

std::string YamlSection::scalarText(const infra::YamlNode& n) {
  if (n.isScalar()) return n.text();
  if (n.isSequence()) return "[a list]";
  if (n.isMap()) return "{a mapping}";
  return "null";
}

bool YamlSection::has(const std::string& key) const { return !node_.find(key).isNull(); }

infra::YamlNode YamlSection::get(const std::string& key) {
  used_.insert(key);
  const infra::YamlNode n = node_.find(key);
  return n.isNull() ? infra::YamlNode() : n;
}

YamlSection YamlSection::section(const std::string& key) {
  return YamlSection(get(key), keyPath(key), source_);
}

std::optional<double> YamlSection::optNumber(const std::string& key, double lo, double hi,
                                             const char* unit) {
  const infra::YamlNode n = get(key);
  if (!n.exists()) return std::nullopt;
  const std::string range = "a number in [" + num(lo) + ", " + num(hi) +
                            "]" + (unit && *unit ? std::string(" ") + unit : std::string());
  if (!n.isScalar()) fail(key, "expected " + range + ", got " + scalarText(n));
  const std::string& s = n.text();
  const auto v = infra::yamlNumber(s);
  if (!v || !std::isfinite(*v) || *v < lo || *v > hi) {
    fail(key, "expected " + range + ", got '" + s + "'");
  }
  return *v;
}

double YamlSection::number(const std::string& key, double def, double lo, double hi,
                           const char* unit) {
  return optNumber(key, lo, hi, unit).value_or(def);
}

std::optional<std::int64_t> YamlSection::optInteger(const std::string& key, std::int64_t lo,
                                                    std::int64_t hi) {
  const infra::YamlNode n = get(key);
  if (!n.exists()) return std::nullopt;
  const std::string range = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n.isScalar()) fail(key, "expected " + range + ", got " + scalarText(n));
  const std::string& s = n.text();
  const auto v = infra::yamlInteger(s);
  if (!v || *v < lo || *v > hi) fail(key, "expected " + range + ", got '" + s + "'");
  return static_cast<std::int64_t>(*v);
}

std::int64_t YamlSection::integer(const std::string& key, std::int64_t def, std::int64_t lo,
                                  std::int64_t hi) {
  return optInteger(key, lo, hi).value_or(def);
}

bool YamlSection::boolean(const std::string& key, bool def) {
  const infra::YamlNode n = get(key);
  if (!n.exists()) return def;
  const std::string s = n.isScalar() ? n.text() : scalarText(n);
  if (const auto b = infra::yamlBool(n.isScalar() ? s : std::string())) return *b;
  fail(key, "expected true or false, got '" + s + "'");
}

std::string YamlSection::text(const std::string& key, const std::string& def) {
  const infra::YamlNode n = get(key);
  if (!n.exists()) return def;
  if (!n.isScalar()) fail(key, "expected a string, got " + scalarText(n));
  return n.text();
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
  const infra::YamlNode n = get(key);
  if (!n.exists()) return def;
  if (n.isScalar()) return {n.text()};
  if (!n.isSequence()) fail(key, "expected a list of names, got " + scalarText(n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const infra::YamlNode e = n.item(i);
    if (!e.isScalar()) fail(key, "expected a list of names, got an element " + scalarText(e));
    out.push_back(e.text());
  }
  return out;
}

void YamlSection::finish() const {
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const infra::YamlNode key = node_.key(i);
    const std::string& k = key.text();
    if (used_.count(k) == 0) {
      std::string known;
      for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
      throw ConfigError(where(key) + keyPath(k) + ": unknown key (known here: " + known + ")");
    }
  }
}

}  // namespace pecman::onboard::app
