// YamlSection: strict, key-path-aware reading of one YAML mapping for the
// onboard config loader.
//
// Every accessor names the full key ("follower.lookahead_time") and the
// source line in its error; finish() rejects keys nobody asked for (typos
// never pass silently). Errors are thrown as ConfigError inside the loader
// and turned into core::Result at its boundary (config.cpp); nothing here
// is used after start-up.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/infra/yaml_node.hpp"

namespace pecman::onboard::app {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlSection {
 public:
  /// node: a mapping, or absent/null (then every key takes its default).
  /// path: "" for the document root, else "follower", "can", ...
  YamlSection(infra::YamlNode node, std::string path, std::string source);

  bool has(const std::string& key) const;
  /// A nested mapping (absent = empty). Marks the key used.
  YamlSection section(const std::string& key);

  double number(const std::string& key, double def, double lo, double hi, const char* unit);
  std::optional<double> optNumber(const std::string& key, double lo, double hi, const char* unit);
  std::int64_t integer(const std::string& key, std::int64_t def, std::int64_t lo, std::int64_t hi);
  std::optional<std::int64_t> optInteger(const std::string& key, std::int64_t lo, std::int64_t hi);
  bool boolean(const std::string& key, bool def);
  std::string text(const std::string& key, const std::string& def);
  /// One of `choices` (exact, case-sensitive).
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& choices);
  /// A sequence of scalars (absent = def).
  std::vector<std::string> list(const std::string& key, const std::vector<std::string>& def);

  /// Throws for keys that were never read.
  void finish() const;

  /// "<source>:<line>: <path.key>: <what>" (line of the key if present).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string keyPath(const std::string& key) const;

 private:
  infra::YamlNode get(const std::string& key);  // absent for a missing or null value
  std::string where(const infra::YamlNode& n) const;
  static std::string scalarText(const infra::YamlNode& n);

  infra::YamlNode node_;  // a mapping or absent
  std::string path_;
  std::string source_;
  std::set<std::string> used_;
};

}  // namespace pecman::onboard::app
