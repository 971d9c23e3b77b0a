#include "shared/infra/yaml_node.hpp"

namespace pecman::infra {

const std::string& YamlNode::text() const {
  static const std::string kNone;
  return store_ && n().kind != YamlKind::kSequence && n().kind != YamlKind::kMapping ? n().text
                                                                                     : kNone;
}

std::size_t YamlNode::size() const {
  if (isSequence()) return n().count;
  if (isMap()) return n().count / 2;
  return 0;
}

YamlNode YamlNode::child(std::size_t k) const {
  return YamlNode(store_, store_->children[n().first + k]);
}

YamlNode YamlNode::item(std::size_t i) const {
  return isSequence() && i < n().count ? child(i) : YamlNode();
}

YamlNode YamlNode::key(std::size_t i) const { return i < size() && isMap() ? child(2 * i) : YamlNode(); }

YamlNode YamlNode::value(std::size_t i) const {
  return i < size() && isMap() ? child(2 * i + 1) : YamlNode();
}

std::size_t YamlNode::findIndex(std::string_view k) const {
  const std::size_t entries = size();
  if (!isMap()) return entries;
  for (std::size_t i = 0; i < entries; ++i) {
    const detail::YamlStoredNode& key = store_->nodes[store_->children[n().first + 2 * i]];
    if (key.kind == YamlKind::kScalar && key.text == k) return i;
  }
  return entries;
}

YamlNode YamlNode::find(std::string_view k) const { return value(findIndex(k)); }

YamlNode YamlNode::findKey(std::string_view k) const { return key(findIndex(k)); }

YamlDocument::YamlDocument() : store_(std::make_unique<detail::YamlStore>()) {
  store_->nodes.emplace_back();  // the null root of an empty document
}

YamlDocument::YamlDocument(std::unique_ptr<detail::YamlStore> store) : store_(std::move(store)) {}

YamlNode YamlDocument::root() const { return YamlNode(store_.get(), store_->root); }

}  // namespace pecman::infra
