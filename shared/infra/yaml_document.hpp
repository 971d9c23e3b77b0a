// The one entry point for YAML input: every loader (onboard, world and
// central configs, map YAML) gets its document here (libyaml events built
// into the immutable model of yaml_node.hpp), then reads it with its own
// typed reader; scalar conversions are in yaml_scalar.hpp.
//
// parseYaml(text, source) is total (never throws, never crashes; a fuzz entry
// point) and strict beyond YAML itself:
//   - text larger than max_bytes, NUL bytes (binary files), [ ] / { } nesting
//     deeper than 16, indentation deeper than 128 columns and more than 16
//     nested '-' / '?' on one line are refused before libyaml sees the text
//     (configs need depth 5; the builder also stops at 200 levels);
//   - a mapping that has the same key twice, at any depth, is refused naming
//     the key path and both lines (a parser that keeps the first would
//     silently ignore `limiter: {max_v: 0.3}` appended to a config);
//   - more than kMaxYamlNodes nodes, aliases counted each time they are
//     used (anchors/aliases are supported, expansion is bounded), and a
//     second document ('---') are refused;
//   - libyaml's own errors (bad syntax, control characters, invalid UTF-8)
//     read "<source>:<line>: YAML syntax: <problem>".
// Errors read "<source>:<line>: <what>"; control bytes are escaped
// (infra::printable). A leading UTF-8 BOM is accepted.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "shared/core/result.hpp"
#include "shared/infra/yaml_node.hpp"

namespace pecman::infra {

/// Largest config text accepted by default [bytes].
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;
/// Largest node count visited in one document (aliases count each time).
inline constexpr std::size_t kMaxYamlNodes = std::size_t{1} << 20;

/// The document in `text` (a null root for an empty document).
core::Result<YamlDocument> parseYaml(std::string_view text, std::string_view source,
                                   std::size_t max_bytes = kMaxConfigBytes);

/// readRegularFile(path, max_bytes) + parseYaml (source = path).
core::Result<YamlDocument> loadYamlFile(const std::string& path,
                                      std::size_t max_bytes = kMaxConfigBytes);

}  // namespace pecman::infra
