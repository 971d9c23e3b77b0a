// YamlReader: strict, typed access to one YAML mapping of a config file.
//
// Every getter names the full key path and the line in its error, e.g.
//   config/world.yaml:14: robots[1].start.yaw: expected a number, got 'north'
// and finish() rejects keys nobody asked for (typos), listing the known ones.
// Errors are thrown as ConfigError and caught by the loader
// (world_config.cpp), whose API returns Result; nothing else sees them.
// Internal to pecman::world.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/infra/yaml_node.hpp"

namespace pecman::world {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlReader {
 public:
  /// `node` must be a mapping (else ConfigError naming `path`). `path` is the
  /// key path of this mapping ("" for the document root, "robots[1]").
  YamlReader(const infra::YamlNode& node, std::string path, std::string source, int fallback_line = 0);

  bool has(const std::string& key);
  /// A finite number in [min, max].
  double number(const std::string& key, double fallback, double min, double max);
  std::optional<double> optNumber(const std::string& key, double min, double max);
  /// A whole number in [min, max].
  long long integer(const std::string& key, long long fallback, long long min, long long max);
  std::optional<long long> optInteger(const std::string& key, long long min, long long max);
  std::uint64_t seed(const std::string& key, std::uint64_t fallback);
  bool boolean(const std::string& key, bool fallback);
  std::optional<std::string> optText(const std::string& key);
  std::string text(const std::string& key, const std::string& fallback);
  /// One of `choices`.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  /// A nested mapping, nullopt if the key is absent.
  std::optional<YamlReader> map(const std::string& key);
  /// A sequence of mappings (error if absent and `required`).
  std::vector<YamlReader> list(const std::string& key, bool required);

  /// ConfigError for any key of this mapping that no getter asked for.
  void finish() const;

  /// "<source>:<line>: <path.key>: <what>" as a ConfigError.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string keyPath(const std::string& key) const;
  const std::string& path() const { return path_; }

 private:
  infra::YamlNode get(const std::string& key);
  std::string scalar(const std::string& key, const infra::YamlNode& v, const char* expected) const;
  int lineOf(const std::string& key) const;

  infra::YamlNode node_;
  std::string path_;
  std::string source_;
  int line_ = 0;
  std::set<std::string> asked_;
};

}  // namespace pecman::world
