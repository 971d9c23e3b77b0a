#include "shared/infra/yaml_document.hpp"

#include <optional>

#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"
#include "shared/infra/yaml_builder.hpp"

namespace pecman::infra {
namespace {

// Bounds on the text's nesting, checked before parsing (configs need depth
// 5); their messages are older than libyaml here and kept.
constexpr int kMaxFlowDepth = 16;
constexpr std::size_t kMaxIndent = 128;
constexpr int kMaxLineIndicators = 16;

core::Error fail(std::string_view source, int line, const std::string& what) {
  return detail::yamlError(source, line, what);
}

// Rejects text that could make the recursive parser go deep or that is not
// text at all.
std::optional<core::Error> guardText(std::string_view text, std::string_view source,
                                     std::size_t max_bytes) {
  if (text.size() > max_bytes) {
    return fail(source, 0,
                "expected a YAML file of at most " + std::to_string(max_bytes) + " bytes, got " +
                    std::to_string(text.size()) + " bytes");
  }
  int line = 1, flow = 0, indicators = 0;
  std::size_t col = 0;
  bool leading = true;
  for (const char c : text) {
    if (c == '\0') return fail(source, line, "unexpected NUL byte (is this a binary file?)");
    if (c == '\n') {
      ++line;
      col = 0;
      indicators = 0;
      leading = true;
      continue;
    }
    if (c == '[' || c == '{') ++flow;
    if ((c == ']' || c == '}') && flow > 0) --flow;
    if (flow > kMaxFlowDepth) return fail(source, line, "nesting of [ ] / { } deeper than 16");
    if (leading && (c == ' ' || c == '\t')) {
      if (++col > kMaxIndent) return fail(source, line, "indentation deeper than 128 columns");
    } else if (leading && (c == '-' || c == '?')) {
      if (++indicators > kMaxLineIndicators) {
        return fail(source, line, "more than 16 nested '-' / '?' indicators on one line");
      }
    } else {
      leading = false;
    }
  }
  return std::nullopt;
}

}  // namespace

core::Result<YamlDocument> parseYaml(std::string_view text, std::string_view source,
                                     std::size_t max_bytes) {
  if (auto bad = guardText(text, source, max_bytes)) return *bad;
  return detail::buildYaml(stripBom(text), source, kMaxYamlNodes);
}

core::Result<YamlDocument> loadYamlFile(const std::string& path, std::size_t max_bytes) {
  auto text = readRegularFile(path, max_bytes);
  if (!text) return text.error();
  return parseYaml(*text, path, max_bytes);
}

}  // namespace pecman::infra
