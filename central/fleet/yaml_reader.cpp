#include "central/fleet/yaml_reader.hpp"

#include <cmath>

#include "shared/infra/yaml_scalar.hpp"

namespace pecman::fleet::detail {
namespace {

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string location(const infra::YamlNode& n) {
  std::string out;
  if (n.line() <= 0) return out;  // a missing key: no position to show
  out.push_back(':');  // appended piecewise: GCC 12 warns (-Wrestrict) on ":" + std::string
  out.append(std::to_string(n.line()));
  return out;
}

}  // namespace

core::Error Reader::error(std::string_view what) const {
  std::string m = source_;
  m.append(location(node_));
  m.append(": key '");
  m.append(path_);
  m.append("': ");
  m.append(what);
  return core::makeError(std::move(m));
}

core::Error Reader::keyError(std::string_view key, std::string_view what) const {
  return child(key).error(what);
}

bool Reader::has(std::string_view key) const {
  return !node_.find(key).isNull();
}

Reader Reader::child(std::string_view key) const {
  return Reader(node_.find(key), join(path_, key), source_);
}

Reader Reader::at(std::size_t i) const {
  return Reader(node_.item(i), path_ + "[" + std::to_string(i) + "]", source_);
}

core::Result<void> Reader::expectKeys(std::initializer_list<std::string_view> allowed) const {
  if (!node_.isMap()) return error("expected a mapping (key: value lines)");
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const infra::YamlNode key = node_.key(i);
    const std::string& k = key.isScalar() ? key.text() : std::string();
    bool ok = false;
    for (auto a : allowed) ok = ok || a == k;
    if (!ok) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      return Reader(key, join(path_, k), source_).error("unknown key (expected one of: " + list + ")");
    }
  }
  return {};
}

core::Result<std::string> Reader::scalar(std::string_view key) const {
  const Reader c = child(key);
  if (!c.node_.isScalar()) return c.error("expected a single value");
  return c.node_.text();
}

core::Result<double> Reader::asNumber() const {
  if (!node_.isScalar()) return error("expected a finite number");
  const std::string& s = node_.text();
  const auto v = infra::yamlNumber(s);
  if (!v || !std::isfinite(*v)) return error("expected a finite number, got '" + s + "'");
  return *v;
}

core::Result<void> Reader::number(std::string_view key, double& out) const {
  if (!has(key)) return {};
  auto v = child(key).asNumber();
  if (!v) return v.error();
  out = *v;
  return {};
}

core::Result<void> Reader::integer(std::string_view key, std::int64_t lo, std::int64_t hi,
                                   std::int64_t& out) const {
  if (!has(key)) return {};
  auto s = scalar(key);
  if (!s) return s.error();
  const auto v = infra::yamlInteger(*s);
  if (!v || *v < lo || *v > hi) {
    return keyError(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                             "], got '" + *s + "'");
  }
  out = *v;
  return {};
}

core::Result<void> Reader::boolean(std::string_view key, bool& out) const {
  if (!has(key)) return {};
  auto s = scalar(key);
  if (!s) return s.error();
  const auto b = infra::yamlBool(*s);
  if (!b) return keyError(key, "expected true or false, got '" + *s + "'");
  out = *b;
  return {};
}

core::Result<void> Reader::string(std::string_view key, std::string& out) const {
  if (!has(key)) return {};
  auto s = scalar(key);
  if (!s) return s.error();
  out = *s;
  return {};
}

}  // namespace pecman::fleet::detail
