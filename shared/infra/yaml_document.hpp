// The one entry point for YAML input: every loader (onboard, world and
// central configs, map YAML) gets its document here, then reads it with its
// own typed reader.
//
// parseYaml(text, source) is total (never throws, never crashes; a fuzz entry
// point) and strict beyond YAML itself:
//   - text larger than max_bytes, NUL bytes (binary files), [ ] / { } nesting
//     deeper than 16, indentation deeper than 128 columns and more than 16
//     nested '-' / '?' on one line are refused before yaml-cpp (which parses
//     recursively) sees the text;
//   - a mapping that has the same key twice, at any depth, is refused naming
//     the key path and both lines: yaml-cpp keeps the first and drops the
//     second, so `limiter: {max_v: 0.3}` appended to a config would be
//     silently ignored;
//   - more than kMaxYamlNodes nodes (alias expansion) are refused.
// Errors read "<source>:<line>: <what>"; control bytes are escaped
// (infra::printable). A leading UTF-8 BOM is accepted.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>

#include "shared/core/result.hpp"

namespace pecman::infra {

/// Largest config text accepted by default [bytes].
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;
/// Largest node count visited in one document (aliases count each time).
inline constexpr std::size_t kMaxYamlNodes = std::size_t{1} << 20;

/// The document in `text` (a null node for an empty document).
core::Result<YAML::Node> parseYaml(std::string_view text, std::string_view source,
                                   std::size_t max_bytes = kMaxConfigBytes);

/// readRegularFile(path, max_bytes) + parseYaml (source = path).
core::Result<YAML::Node> loadYamlFile(const std::string& path,
                                      std::size_t max_bytes = kMaxConfigBytes);

/// The 1-based line of `node`, `fallback` for a node without a position.
int yamlLine(const YAML::Node& node, int fallback = 0);

}  // namespace pecman::infra
