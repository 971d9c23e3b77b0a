#include "tools/demo/demo_yaml.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cstdio>

namespace pecman::demo {

using infra::YamlKind;

YamlTree YamlTree::fromNode(const infra::YamlNode& node) {
  YamlTree t;
  t.kind_ = node.kind();
  t.quoted_ = node.quoted();
  t.flow_ = node.flow();
  if (node.isScalar()) t.text_ = node.text();
  if (node.isSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) t.items_.push_back(fromNode(node.item(i)));
  }
  if (node.isMap()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      t.entries_.emplace_back(node.key(i).text(), fromNode(node.value(i)));
    }
  }
  return t;
}

YamlTree YamlTree::text(std::string s) {
  YamlTree t;
  t.kind_ = YamlKind::kScalar;
  t.text_ = std::move(s);
  return t;
}

YamlTree YamlTree::number(double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);  // shortest round trip
  return text(std::string(buf.data(), r.ptr));
}

YamlTree YamlTree::integer(std::int64_t v) { return text(std::to_string(v)); }

YamlTree YamlTree::flowList(std::vector<YamlTree> items) {
  YamlTree t;
  t.kind_ = YamlKind::kSequence;
  t.flow_ = true;
  t.items_ = std::move(items);
  return t;
}

YamlTree YamlTree::flowMap(std::vector<std::pair<std::string, YamlTree>> entries) {
  YamlTree t;
  t.kind_ = YamlKind::kMapping;
  t.flow_ = true;
  t.entries_ = std::move(entries);
  return t;
}

YamlTree& YamlTree::operator[](std::string_view key) {
  if (kind_ != YamlKind::kMapping) *this = YamlTree{};
  kind_ = YamlKind::kMapping;
  for (auto& [k, v] : entries_) {
    if (k == key) return v;
  }
  entries_.emplace_back(std::string(key), YamlTree{});
  return entries_.back().second;
}

void YamlTree::push(YamlTree item) {
  if (kind_ != YamlKind::kSequence) *this = YamlTree{};
  kind_ = YamlKind::kSequence;
  items_.push_back(std::move(item));
}

namespace {

bool isNullText(std::string_view s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

// Plain text that any YAML parser reads back as the same string: letters,
// digits and . _ / + - : (no ':' at the end, no leading '-' before a
// non-number), never a null spelling.
bool plainIsSafe(std::string_view s) {
  if (isNullText(s) || s.back() == ':') return false;
  if (s.front() == '-' && (s.size() == 1 || !(std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.'))) {
    return false;
  }
  for (const char c : s) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '/' ||
                    c == '+' || c == '-' || c == ':';
    if (!ok) return false;
  }
  return true;
}

// Appended piecewise throughout: GCC 12 warns (-Wrestrict) on "x" + std::string.
void appendQuoted(std::string_view s, std::string& out) {
  out += '"';
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  out += '"';
}

void appendScalar(std::string_view s, bool was_quoted, std::string& out) {
  if (!was_quoted && plainIsSafe(s)) {
    out += s;
  } else {
    appendQuoted(s, out);
  }
}

}  // namespace

class YamlEmitter {
 public:
  static void inlineText(const YamlTree& t, std::string& out) {
    switch (t.kind_) {
      case YamlKind::kNull: out += '~'; return;
      case YamlKind::kScalar: appendScalar(t.text_, t.quoted_, out); return;
      case YamlKind::kSequence:
        out += '[';
        for (std::size_t i = 0; i < t.items_.size(); ++i) {
          if (i > 0) out += ", ";
          inlineText(t.items_[i], out);
        }
        out += ']';
        return;
      case YamlKind::kMapping: break;
    }
    out += '{';
    for (std::size_t i = 0; i < t.entries_.size(); ++i) {
      if (i > 0) out += ", ";
      appendScalar(t.entries_[i].first, false, out);
      out += ": ";
      inlineText(t.entries_[i].second, out);
    }
    out += '}';
  }

  static bool isBlock(const YamlTree& t) {
    return !t.flow_ && ((t.kind_ == YamlKind::kMapping && !t.entries_.empty()) ||
                        (t.kind_ == YamlKind::kSequence && !t.items_.empty()));
  }

  // `t` after a key or "-": inline on this line, or a block on the next lines.
  static void after(const YamlTree& t, std::size_t indent, std::string& out) {
    if (!isBlock(t)) {
      out += ' ';
      inlineText(t, out);
      out += '\n';
      return;
    }
    out += '\n';
    block(t, indent, out);
  }

  // `t` (a block collection) as lines indented by `indent` columns.
  static void block(const YamlTree& t, std::size_t indent, std::string& out) {
    if (t.kind_ == YamlKind::kMapping) {
      for (const auto& [k, v] : t.entries_) {
        out.append(indent, ' ');
        appendScalar(k, false, out);
        out += ':';
        after(v, indent + 2, out);
      }
      return;
    }
    for (const YamlTree& item : t.items_) {
      out.append(indent, ' ');
      out += '-';
      if (!isBlock(item)) {
        after(item, indent + 2, out);
        continue;
      }
      std::string nested;  // its first line continues after "- "
      block(item, indent + 2, nested);
      out += ' ';
      out.append(nested, indent + 2);
    }
  }
};

std::string emitYaml(const YamlTree& tree) {
  std::string out;
  if (YamlEmitter::isBlock(tree)) {
    YamlEmitter::block(tree, 0, out);
  } else {
    YamlEmitter::inlineText(tree, out);
    out += '\n';
  }
  return out;
}

}  // namespace pecman::demo
