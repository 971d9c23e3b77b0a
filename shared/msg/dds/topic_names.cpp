#include "shared/msg/dds/topic_names.hpp"

#include <cctype>

namespace pecman::dds {

namespace {
core::Error nameError(std::string_view name, std::string_view why) {
  return core::makeError("ROS topic '" + std::string(name) + "': " + std::string(why));
}
bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/'; }
}  // namespace

Result<void> validateRosTopic(std::string_view t) {
  if (t.empty()) return nameError(t, "is empty");
  if (t.front() != '/') return nameError(t, "must start with '/' (fully qualified)");
  if (t.size() == 1) return nameError(t, "has no name after '/'");
  if (t.back() == '/') return nameError(t, "must not end with '/'");
  if (t.size() > kMaxRosTopicLength) {
    return nameError(t, "is " + std::to_string(t.size()) + " characters, limit " + std::to_string(kMaxRosTopicLength));
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (!isNameChar(c)) return nameError(t, "has invalid character '" + std::string(1, c) + "' at " + std::to_string(i));
    if (c == '/' && i + 1 < t.size()) {
      if (t[i + 1] == '/') return nameError(t, "contains '//'");
      if (std::isdigit(static_cast<unsigned char>(t[i + 1]))) {
        return nameError(t, "has a token starting with a digit at " + std::to_string(i + 1));
      }
    }
  }
  return {};
}

Result<std::string> ddsTopicName(std::string_view ros_topic) {
  if (auto r = validateRosTopic(ros_topic); !r) return r.error();
  return "rt" + std::string(ros_topic);
}

Result<std::string> rosTopic(std::string_view ns, std::string_view name) {
  if (name.empty() || name.front() == '/') {
    return core::makeError("ROS topic name '" + std::string(name) + "' must be relative and non-empty");
  }
  std::string full;
  if (ns.empty() || ns == "/") {
    full = "/";
  } else {
    if (ns.front() != '/') full = "/";
    full += ns;
    if (full.back() != '/') full += '/';
  }
  full += name;
  if (auto r = validateRosTopic(full); !r) return r.error();
  return full;
}

std::optional<std::string> rosTopicFromDds(std::string_view dds_topic) {
  if (dds_topic.size() < 4 || dds_topic.substr(0, 3) != "rt/") return std::nullopt;
  return std::string(dds_topic.substr(2));
}

std::optional<std::string> rosTypeFromDds(std::string_view t) {
  const std::size_t mid = t.find("::dds_::");
  if (mid == std::string_view::npos || t.size() < mid + 10 || t.back() != '_') return std::nullopt;
  const std::size_t sep = t.substr(0, mid).rfind("::");
  if (sep == std::string_view::npos || sep == 0) return std::nullopt;
  const std::string_view pkg = t.substr(0, sep);
  const std::string_view kind = t.substr(sep + 2, mid - sep - 2);
  const std::string_view type = t.substr(mid + 8, t.size() - mid - 9);
  if (pkg.find("::") != std::string_view::npos || kind.empty() || type.empty()) return std::nullopt;
  return std::string(pkg) + "/" + std::string(kind) + "/" + std::string(type);
}

}  // namespace pecman::dds
