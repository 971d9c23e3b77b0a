// libyaml events -> detail::YamlStore, without recursion: open collections
// are frames on a stack, their children collect in one pending array and are
// copied to the store when the collection ends (children always end before
// their parent, so every collection's children are contiguous).
#include "shared/infra/yaml_builder.hpp"

#include <yaml.h>

#include <cstdio>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "shared/infra/text.hpp"

namespace pecman::infra::detail {
namespace {

// A mapping with more keys than this checks duplicates with a hash map.
constexpr std::size_t kLinearKeys = 16;

bool isNullText(std::string_view s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

struct Frame {
  std::uint32_t node = 0;
  std::size_t pending_start = 0;  // this collection's children: pending_[pending_start ..]
  std::uint64_t expanded_start = 0;
  std::string anchor;
  std::unique_ptr<std::unordered_map<std::string, int>> key_lines;  // large mappings only
};

struct Anchored {
  std::uint32_t node = 0;
  std::uint64_t weight = 0;  // nodes with aliases expanded
};

// Frees a libyaml event however the loop iteration ends.
struct EventGuard {
  yaml_event_t* event;
  ~EventGuard() { yaml_event_delete(event); }
};

class Builder {
 public:
  Builder(std::string_view text, std::string_view source, std::size_t max_nodes)
      : text_(text), source_(source), max_nodes_(max_nodes), store_(std::make_unique<YamlStore>()) {
    yaml_parser_initialize(&parser_);
    yaml_parser_set_encoding(&parser_, YAML_UTF8_ENCODING);
    yaml_parser_set_input_string(&parser_, reinterpret_cast<const unsigned char*>(text.data()),
                                 text.size());
  }
  ~Builder() { yaml_parser_delete(&parser_); }
  Builder(const Builder&) = delete;
  Builder& operator=(const Builder&) = delete;

  core::Result<YamlDocument> run() {
    bool root_set = false;
    for (;;) {
      yaml_event_t ev;
      if (!yaml_parser_parse(&parser_, &ev)) return syntaxError();
      const EventGuard guard{&ev};
      if (ev.type == YAML_STREAM_END_EVENT) break;
      // After a refusal the rest is only parsed: a syntax error wins, as when
      // the whole text was parsed before any check.
      if (!error_) handle(ev, root_set);
      if (error_ && stop_) break;
    }
    if (error_) return *error_;
    if (!root_set) return YamlDocument();
    return YamlDocument(std::move(store_));
  }

 private:
  void handle(const yaml_event_t& ev, bool& root_set) {
    const int line = static_cast<int>(ev.start_mark.line) + 1;
    switch (ev.type) {
      case YAML_DOCUMENT_START_EVENT:
        if (documents_++ > 0) refuse(line, "a second YAML document ('---'): one document per file");
        break;
      case YAML_SCALAR_EVENT: scalar(ev, root_set); break;
      case YAML_SEQUENCE_START_EVENT:
      case YAML_MAPPING_START_EVENT: open(ev); break;
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT: close(root_set); break;
      case YAML_ALIAS_EVENT: alias(ev, root_set); break;
      default: break;
    }
  }

  std::uint32_t newNode(const yaml_event_t& ev, YamlKind kind) {
    YamlStoredNode n;
    n.kind = kind;
    n.line = static_cast<int>(ev.start_mark.line) + 1;
    n.column = static_cast<int>(ev.start_mark.column) + 1;
    const int line = n.line;
    store_->nodes.push_back(std::move(n));
    ++expanded_;
    if (expanded_ > max_nodes_) refuseNodes(line);
    return static_cast<std::uint32_t>(store_->nodes.size() - 1);
  }

  void scalar(const yaml_event_t& ev, bool& root_set) {
    const auto& s = ev.data.scalar;
    std::string text(reinterpret_cast<const char*>(s.value), s.length);
    const bool plain = s.style == YAML_PLAIN_SCALAR_STYLE || s.style == YAML_ANY_SCALAR_STYLE;
    const bool null = plain && s.tag == nullptr && isNullText(text);
    const std::uint32_t i = newNode(ev, null ? YamlKind::kNull : YamlKind::kScalar);
    YamlStoredNode& n = store_->nodes[i];
    n.text = std::move(text);
    n.quoted = !plain;
    if (s.anchor) anchors_[reinterpret_cast<const char*>(s.anchor)] = Anchored{i, 1};
    add(i, root_set);
  }

  void open(const yaml_event_t& ev) {
    const bool seq = ev.type == YAML_SEQUENCE_START_EVENT;
    if (frames_.size() >= kMaxYamlDepth) {
      stop_ = true;  // libyaml's own stacks grow with the rest: stop here
      refuse(static_cast<int>(ev.start_mark.line) + 1,
             "nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels");
      return;
    }
    Frame f;
    f.expanded_start = expanded_;
    f.node = newNode(ev, seq ? YamlKind::kSequence : YamlKind::kMapping);
    f.pending_start = pending_.size();
    const yaml_char_t* anchor = seq ? ev.data.sequence_start.anchor : ev.data.mapping_start.anchor;
    if (anchor) f.anchor = reinterpret_cast<const char*>(anchor);
    store_->nodes[f.node].flow = seq ? ev.data.sequence_start.style == YAML_FLOW_SEQUENCE_STYLE
                                     : ev.data.mapping_start.style == YAML_FLOW_MAPPING_STYLE;
    frames_.push_back(std::move(f));
  }

  void close(bool& root_set) {
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    YamlStoredNode& n = store_->nodes[f.node];
    n.first = static_cast<std::uint32_t>(store_->children.size());
    n.count = static_cast<std::uint32_t>(pending_.size() - f.pending_start);
    store_->children.insert(store_->children.end(),
                            pending_.begin() + static_cast<std::ptrdiff_t>(f.pending_start),
                            pending_.end());
    pending_.resize(f.pending_start);
    if (!f.anchor.empty()) anchors_[f.anchor] = Anchored{f.node, expanded_ - f.expanded_start};
    add(f.node, root_set);
  }

  void alias(const yaml_event_t& ev, bool& root_set) {
    const int line = static_cast<int>(ev.start_mark.line) + 1;
    const std::string name(reinterpret_cast<const char*>(ev.data.alias.anchor));
    const auto it = anchors_.find(name);
    if (it == anchors_.end()) {
      refuse(line, "YAML syntax: alias '*" + name + "' names no anchor defined before it");
      return;
    }
    expanded_ += it->second.weight;
    if (expanded_ > max_nodes_) {
      refuseNodes(line);
      return;
    }
    add(it->second.node, root_set);
  }

  // A finished node becomes the root or the next child of the open collection.
  void add(std::uint32_t node, bool& root_set) {
    if (error_) return;
    if (frames_.empty()) {
      store_->root = node;
      root_set = true;
      return;
    }
    Frame& top = frames_.back();
    const std::size_t count = pending_.size() - top.pending_start;
    const YamlStoredNode& n = store_->nodes[node];
    if (store_->nodes[top.node].kind == YamlKind::kMapping && count % 2 == 0 &&
        n.kind == YamlKind::kScalar) {
      checkDuplicate(top, n);
    }
    pending_.push_back(node);
  }

  void checkDuplicate(Frame& top, const YamlStoredNode& key) {
    const std::size_t count = pending_.size() - top.pending_start;
    int first_line = 0;
    if (count / 2 < kLinearKeys) {
      for (std::size_t k = top.pending_start; k < pending_.size() && first_line == 0; k += 2) {
        const YamlStoredNode& other = store_->nodes[pending_[k]];
        if (other.kind == YamlKind::kScalar && other.text == key.text) first_line = other.line;
      }
    } else {
      if (!top.key_lines) {
        top.key_lines = std::make_unique<std::unordered_map<std::string, int>>();
        for (std::size_t k = top.pending_start; k < pending_.size(); k += 2) {
          const YamlStoredNode& other = store_->nodes[pending_[k]];
          if (other.kind == YamlKind::kScalar) top.key_lines->emplace(other.text, other.line);
        }
      }
      const auto [pos, fresh] = top.key_lines->emplace(key.text, key.line);
      if (!fresh) first_line = pos->second;
    }
    if (first_line != 0) {
      refuse(key.line, "key '" + keyPath(key.text) + "' given twice (first on line " +
                           std::to_string(first_line) + ")");
    }
  }

  // "robots[1].name": the open collections' positions, then `key`.
  std::string keyPath(const std::string& key) const {
    std::string path;
    for (std::size_t f = 0; f + 1 < frames_.size(); ++f) {
      const std::size_t begin = frames_[f].pending_start, end = frames_[f + 1].pending_start;
      if (store_->nodes[frames_[f].node].kind == YamlKind::kSequence) {
        path += '[';  // appended piecewise: GCC 12 warns (-Wrestrict) on "[" + std::string
        path += std::to_string(end - begin);
        path += ']';
        continue;
      }
      const YamlStoredNode* k = (end - begin) % 2 == 1 ? &store_->nodes[pending_[end - 1]] : nullptr;
      if (!path.empty()) path += '.';
      path += k && k->kind == YamlKind::kScalar ? k->text : std::string("?");
    }
    if (!path.empty()) path += '.';
    path += key;
    return path;
  }

  void refuse(int line, const std::string& what) {
    if (!error_) error_ = yamlError(source_, line, what);
  }

  void refuseNodes(int line) {
    refuse(line, "more than " + std::to_string(max_nodes_) + " YAML nodes (aliases expanding?)");
  }

  core::Error syntaxError() const;

  std::string_view text_;
  std::string_view source_;
  std::size_t max_nodes_;
  yaml_parser_t parser_;
  std::unique_ptr<YamlStore> store_;
  std::vector<Frame> frames_;
  std::vector<std::uint32_t> pending_;
  std::unordered_map<std::string, Anchored> anchors_;
  std::uint64_t expanded_ = 0;
  int documents_ = 0;
  std::optional<core::Error> error_;
  bool stop_ = false;  // return error_ without parsing the rest
};

core::Error Builder::syntaxError() const {
  const yaml_parser_t& p = parser_;
  if (p.error == YAML_MEMORY_ERROR) return yamlError(source_, 0, "YAML syntax: out of memory");
  std::string what = "YAML syntax: ";
  what += p.problem ? p.problem : "unknown error";
  int line = static_cast<int>(p.problem_mark.line) + 1;
  if (p.error == YAML_READER_ERROR) {
    // Reader errors (bad UTF-8, control characters) carry a byte offset only.
    line = 1;
    for (std::size_t i = 0; i < p.problem_offset && i < text_.size(); ++i) line += text_[i] == '\n';
    if (p.problem_value >= 0) {
      char buf[24];
      std::snprintf(buf, sizeof buf, " (0x%02X)", static_cast<unsigned>(p.problem_value));
      what += buf;
    }
  } else if (p.context) {
    what += std::string(" (") + p.context + " on line " +
            std::to_string(p.context_mark.line + 1) + ")";
  }
  return yamlError(source_, line, what);
}

}  // namespace

core::Error yamlError(std::string_view source, int line, const std::string& what) {
  std::string m(source);
  if (line > 0) {
    m += ':';  // appended piecewise: GCC 12 warns (-Wrestrict) on ":" + std::string
    m += std::to_string(line);
  }
  m += ": ";
  m += what;
  return core::Error{printable(m)};
}

core::Result<YamlDocument> buildYaml(std::string_view text, std::string_view source,
                                     std::size_t max_nodes) {
  return Builder(text, source, max_nodes).run();
}

}  // namespace pecman::infra::detail
