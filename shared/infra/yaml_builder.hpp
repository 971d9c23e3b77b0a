// Internal to pecman::infra_yaml: the YAML document from libyaml events
// (yaml_builder.cpp) and the "<source>:<line>: <what>" error text.
#pragma once

#include <string>
#include <string_view>

#include "shared/core/result.hpp"
#include "shared/infra/yaml_node.hpp"

namespace pecman::infra::detail {

/// Deepest collection nesting built (a backstop behind parseYaml's text
/// guard; the builder keeps an explicit stack and never recurses).
inline constexpr std::size_t kMaxYamlDepth = 200;

/// "<source>:<line>: <what>" (no ":<line>" for line 0), control bytes escaped.
core::Error yamlError(std::string_view source, int line, const std::string& what);

/// The document of UTF-8 `text` (no BOM), refusing duplicate keys, more than
/// `max_nodes` nodes with aliases expanded, nesting deeper than kMaxYamlDepth
/// and a second document.
core::Result<YamlDocument> buildYaml(std::string_view text, std::string_view source,
                                     std::size_t max_nodes);

}  // namespace pecman::infra::detail
