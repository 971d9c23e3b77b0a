// Strict YAML field reading for the server config: every value is read
// through a Reader that knows its key path ("robots[1].transform.yaw"), so
// each error names the key; unknown keys are errors (typos never pass
// silently). Internal to pecman::fleet (config.cpp).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "shared/core/result.hpp"
#include "shared/infra/yaml_node.hpp"

namespace pecman::fleet::detail {

class Reader {
 public:
  Reader(infra::YamlNode node, std::string path, std::string source)
      : node_(node), path_(std::move(path)), source_(std::move(source)) {}

  const std::string& path() const { return path_; }
  bool isMap() const { return node_.isMap(); }
  bool isSequence() const { return node_.isSequence(); }
  std::size_t size() const { return node_.size(); }
  bool has(std::string_view key) const;
  /// The child map/sequence entry (its path extended).
  Reader child(std::string_view key) const;
  Reader at(std::size_t i) const;

  /// Error unless this is a map whose keys are all in `allowed`.
  core::Result<void> expectKeys(std::initializer_list<std::string_view> allowed) const;

  // Optional scalars: leave `out` unchanged if the key is absent.
  core::Result<void> number(std::string_view key, double& out) const;
  core::Result<void> integer(std::string_view key, std::int64_t lo, std::int64_t hi, std::int64_t& out) const;
  core::Result<void> boolean(std::string_view key, bool& out) const;
  core::Result<void> string(std::string_view key, std::string& out) const;

  /// This node as a finite number.
  core::Result<double> asNumber() const;

  core::Error error(std::string_view what) const;
  core::Error keyError(std::string_view key, std::string_view what) const;

 private:
  core::Result<std::string> scalar(std::string_view key) const;
  infra::YamlNode node_;
  std::string path_;
  std::string source_;
};

}  // namespace pecman::fleet::detail
