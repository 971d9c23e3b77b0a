// YamlTree: an editable copy of a parsed YAML document and its emitter, for
// pecman-demo's generated configs (demo_config.cpp: the shipped
// config/*.yaml with a run's keys replaced).
//
// emitYaml writes block mappings and sequences, [ ] / { } for collections
// that were flow in the source or are made flow here, and plain scalars
// only when they read back as the same text (else double-quoted, escaped).
// Comments are not kept. Recursion is bounded by the parsed document's
// depth (infra::parseYaml refuses deep nesting).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shared/infra/yaml_node.hpp"

namespace pecman::demo {

class YamlTree {
 public:
  YamlTree() = default;  // null
  /// A deep copy of `node` (aliases expanded).
  static YamlTree fromNode(const infra::YamlNode& node);
  /// A scalar written plain where that reads back the same.
  static YamlTree text(std::string s);
  static YamlTree number(double v);
  static YamlTree integer(std::int64_t v);
  /// A [a, b, ...] sequence.
  static YamlTree flowList(std::vector<YamlTree> items);
  /// A {k: v, ...} mapping.
  static YamlTree flowMap(std::vector<std::pair<std::string, YamlTree>> entries);

  /// The value of `key`, appended (null) if missing; a null becomes an empty
  /// mapping first. Not for sequences or scalars (they become mappings).
  YamlTree& operator[](std::string_view key);
  void push(YamlTree item);

  infra::YamlKind kind() const { return kind_; }

 private:
  friend class YamlEmitter;
  infra::YamlKind kind_ = infra::YamlKind::kNull;
  bool quoted_ = false;
  bool flow_ = false;
  std::string text_;
  std::vector<YamlTree> items_;
  std::vector<std::pair<std::string, YamlTree>> entries_;
};

/// The YAML text of `tree` (ends with a newline).
std::string emitYaml(const YamlTree& tree);

}  // namespace pecman::demo
