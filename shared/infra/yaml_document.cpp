#include "shared/infra/yaml_document.hpp"

#include <map>
#include <optional>

#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"

namespace pecman::infra {
namespace {

// yaml-cpp parses recursively; these bounds keep the recursion shallow for
// any input (configs need depth 5).
constexpr int kMaxFlowDepth = 16;
constexpr std::size_t kMaxIndent = 128;
constexpr int kMaxLineIndicators = 16;

core::Error fail(std::string_view source, int line, const std::string& what) {
  std::string m(source);
  if (line > 0) {
    m += ':';  // appended piecewise: GCC 12 warns (-Wrestrict) on ":" + std::string
    m += std::to_string(line);
  }
  m += ": ";
  m += what;
  return core::Error{printable(m)};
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

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Walks the document: duplicate keys in any mapping, and a node budget.
class DuplicateCheck {
 public:
  explicit DuplicateCheck(std::string_view source) : source_(source) {}

  std::optional<core::Error> visit(const YAML::Node& n, const std::string& path) {
    if (++visited_ > kMaxYamlNodes) {
      return fail(
          source_, yamlLine(n),
          "more than " + std::to_string(kMaxYamlNodes) + " YAML nodes (aliases expanding?)");
    }
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) {
        if (auto e = visit(n[i], path + "[" + std::to_string(i) + "]")) return e;
      }
    } else if (n.IsMap()) {
      return visitMap(n, path);
    }
    return std::nullopt;
  }

 private:
  std::optional<core::Error> visitMap(const YAML::Node& n, const std::string& path) {
    std::map<std::string, int> first_line;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
      const int line = yamlLine(it->first);
      const std::string key_path = join(path, key);
      if (it->first.IsScalar()) {
        if (auto [pos, fresh] = first_line.emplace(key, line); !fresh) {
          return fail(source_, line,
                      "key '" + key_path + "' given twice (first on line " +
                          std::to_string(pos->second) + ")");
        }
      }
      if (auto e = visit(it->second, key_path)) return e;
    }
    return std::nullopt;
  }

  std::string_view source_;
  std::size_t visited_ = 0;
};

}  // namespace

int yamlLine(const YAML::Node& node, int fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark m = node.Mark();
  return m.line >= 0 ? m.line + 1 : fallback;
}

core::Result<YAML::Node> parseYaml(std::string_view text, std::string_view source,
                                   std::size_t max_bytes) {
  if (auto bad = guardText(text, source, max_bytes)) return *bad;
  YAML::Node doc;
  try {
    doc = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    return fail(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax: " + e.msg);
  } catch (const std::exception& e) {
    return fail(source, 0, std::string("YAML syntax: ") + e.what());
  }
  if (auto dup = DuplicateCheck(source).visit(doc, "")) return *dup;
  return doc;
}

core::Result<YAML::Node> loadYamlFile(const std::string& path, std::size_t max_bytes) {
  auto text = readRegularFile(path, max_bytes);
  if (!text) return text.error();
  return parseYaml(*text, path, max_bytes);
}

}  // namespace pecman::infra
