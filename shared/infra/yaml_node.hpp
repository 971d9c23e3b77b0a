// The YAML document model every loader reads: an immutable tree of scalar,
// sequence and mapping nodes built from libyaml events by parseYaml
// (yaml_document.hpp).
//
//   - YamlDocument owns the nodes (one flat array; aliases share the node
//     they refer to, nothing is copied). Moving it keeps every YamlNode valid.
//   - YamlNode is a cheap view (document + index). A default YamlNode is
//     "absent" (a missing key, an index past the end): every accessor works
//     on it and answers "nothing" (isNull(), size() 0, line() 0).
//   - Mapping entries keep file order; keys are nodes (scalar keys in
//     practice; find() compares scalar keys only).
//   - A plain untagged scalar "", "~", "null", "Null" or "NULL" is a null
//     node (as in yaml-cpp): `key:` and `key: ~` read as "not given". A
//     quoted "null" is the text null.
//   - Lines and columns are 1-based; a node made by an alias reports the
//     position of the anchored node.
// Converting scalar text to numbers and booleans: yaml_scalar.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace pecman::infra {

enum class YamlKind : std::uint8_t { kNull, kScalar, kSequence, kMapping };

namespace detail {

struct YamlStoredNode {
  YamlKind kind = YamlKind::kNull;
  bool quoted = false;  // a single- or double-quoted (or literal/folded) scalar
  bool flow = false;    // a [ ] / { } collection
  int line = 0;
  int column = 0;
  std::uint32_t first = 0;  // children: store.children[first .. first + count)
  std::uint32_t count = 0;  // mapping: key, value, key, value ...
  std::string text;         // scalar text (the original spelling for null)
};

struct YamlStore {
  std::vector<YamlStoredNode> nodes;
  std::vector<std::uint32_t> children;
  std::uint32_t root = 0;
};

}  // namespace detail

class YamlNode {
 public:
  YamlNode() = default;

  /// False for an absent node (a missing key, an index past the end).
  bool exists() const { return store_ != nullptr; }
  YamlKind kind() const { return store_ ? n().kind : YamlKind::kNull; }
  /// Absent, or null (`key:`, `key: ~`).
  bool isNull() const { return kind() == YamlKind::kNull; }
  bool isScalar() const { return kind() == YamlKind::kScalar; }
  bool isSequence() const { return kind() == YamlKind::kSequence; }
  bool isMap() const { return kind() == YamlKind::kMapping; }

  /// Scalar text ("" for collections and absent nodes; "~" / "null" / ""
  /// for a null node, as written).
  const std::string& text() const;
  bool quoted() const { return store_ && n().quoted; }
  bool flow() const { return store_ && n().flow; }
  /// 1-based, 0 for an absent node or an empty document.
  int line() const { return store_ ? n().line : 0; }
  int column() const { return store_ ? n().column : 0; }

  /// Items of a sequence, entries of a mapping, 0 otherwise.
  std::size_t size() const;
  /// Sequence item `i` (absent past the end or if not a sequence).
  YamlNode item(std::size_t i) const;
  /// Key / value of mapping entry `i` (absent past the end or if not a mapping).
  YamlNode key(std::size_t i) const;
  YamlNode value(std::size_t i) const;
  /// The value of scalar key `k` (absent if not a mapping or no such key).
  YamlNode find(std::string_view k) const;
  /// The key node of scalar key `k` (its line), absent like find().
  YamlNode findKey(std::string_view k) const;

 private:
  friend class YamlDocument;
  YamlNode(const detail::YamlStore* s, std::uint32_t i) : store_(s), index_(i) {}
  const detail::YamlStoredNode& n() const { return store_->nodes[index_]; }
  YamlNode child(std::size_t k) const;
  std::size_t findIndex(std::string_view k) const;  // entry index or size()

  const detail::YamlStore* store_ = nullptr;
  std::uint32_t index_ = 0;
};

class YamlDocument {
 public:
  YamlDocument();
  explicit YamlDocument(std::unique_ptr<detail::YamlStore> store);

  /// The root node: a null node for an empty document.
  YamlNode root() const;
  /// Nodes stored (an alias adds none).
  std::size_t storedNodes() const { return store_->nodes.size(); }

 private:
  std::unique_ptr<detail::YamlStore> store_;
};

}  // namespace pecman::infra
