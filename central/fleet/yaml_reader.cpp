#include "central/fleet/yaml_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace pecman::fleet::detail {
namespace {

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string location(const YAML::Node& n) {
  if (!n.IsDefined()) return {};  // a missing key: no position to show
  const YAML::Mark m = n.Mark();
  std::string out;
  if (m.line < 0) return out;
  out.push_back(':');
  out.append(std::to_string(m.line + 1));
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
  const YAML::Node& self = node_;
  return self.IsMap() && self[std::string(key)].IsDefined() && !self[std::string(key)].IsNull();
}

Reader Reader::child(std::string_view key) const {
  const YAML::Node& self = node_;  // const lookup: never inserts the key
  YAML::Node n = self.IsMap() ? self[std::string(key)] : YAML::Node(YAML::NodeType::Undefined);
  return Reader(n, join(path_, key), source_);
}

Reader Reader::at(std::size_t i) const {
  return Reader(node_[i], path_ + "[" + std::to_string(i) + "]", source_);
}

core::Result<void> Reader::expectKeys(std::initializer_list<std::string_view> allowed) const {
  if (!node_.IsMap()) return error("expected a mapping (key: value lines)");
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>("");
    bool ok = false;
    for (auto a : allowed) ok = ok || a == k;
    if (!ok) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      return Reader(kv.first, join(path_, k), source_).error("unknown key (expected one of: " + list + ")");
    }
  }
  return {};
}

core::Result<std::string> Reader::scalar(std::string_view key) const {
  const Reader c = child(key);
  if (!c.node_.IsScalar()) return c.error("expected a single value");
  return c.node_.Scalar();
}

core::Result<double> Reader::asNumber() const {
  if (!node_.IsScalar()) return error("expected a finite number");
  const std::string& s = node_.Scalar();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    return error("expected a finite number, got '" + s + "'");
  }
  return v;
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
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s->c_str(), &end, 10);
  if (s->empty() || end != s->c_str() + s->size() || errno == ERANGE || v < lo || v > hi) {
    return keyError(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                             "], got '" + *s + "'");
  }
  out = v;
  return {};
}

core::Result<void> Reader::boolean(std::string_view key, bool& out) const {
  if (!has(key)) return {};
  auto s = scalar(key);
  if (!s) return s.error();
  if (*s == "true" || *s == "yes" || *s == "on") {
    out = true;
  } else if (*s == "false" || *s == "no" || *s == "off") {
    out = false;
  } else {
    return keyError(key, "expected true or false, got '" + *s + "'");
  }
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
