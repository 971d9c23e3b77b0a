// The ROS interface package (shared/msg/ros/pecman_msgs/msg/*.msg) and our IDL
// (shared/msg/idl/pecman_msgs.idl) must describe the same wire layout: XCDR1
// @final carries no names, and ROS matches only on the type name, so a field
// order or type difference would silently garble samples for ROS users.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Field {
  std::string type;  // normalised IDL spelling
  std::string name;
  bool operator==(const Field&) const = default;
};
std::ostream& operator<<(std::ostream& os, const Field& f) { return os << f.type << " " << f.name; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string idlTypeOfMsg(const std::string& t) {
  static const std::map<std::string, std::string> prim = {
      {"bool", "boolean"}, {"uint8", "uint8"}, {"int8", "int8"}, {"int32", "long"}, {"uint32", "unsigned long"},
      {"int64", "long long"}, {"uint64", "unsigned long long"}, {"float32", "float"}, {"float64", "double"},
      {"string", "string"}};
  if (t.size() > 2 && t.substr(t.size() - 2) == "[]") return "sequence<" + idlTypeOfMsg(t.substr(0, t.size() - 2)) + ">";
  if (auto it = prim.find(t); it != prim.end()) return it->second;
  const auto slash = t.find('/');
  const std::string pkg = slash == std::string::npos ? "pecman_msgs" : t.substr(0, slash);
  const std::string name = slash == std::string::npos ? t : t.substr(slash + 1);
  return pkg + "::msg::dds_::" + name + "_";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// Fields and constants ("NAME" -> "value") of a .msg file.
void parseMsg(const std::string& text, std::vector<Field>& fields, std::map<std::string, std::string>& consts) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    if (const auto eq = line.find('='); eq != std::string::npos) {
      const auto w = words(line.substr(0, eq));
      ASSERT_EQ(w.size(), 2u) << line;
      consts[w[1]] = trim(line.substr(eq + 1));
      continue;
    }
    const auto w = words(line);
    ASSERT_EQ(w.size(), 2u) << line;
    fields.push_back(Field{idlTypeOfMsg(w[0]), w[1]});
  }
}

/// Body of `struct <name>_ { ... };` or `module <name>_Constants { ... };`.
std::string block(const std::string& idl, const std::string& head) {
  const auto start = idl.find(head);
  if (start == std::string::npos) return "";
  const auto open = idl.find('{', start);
  const auto close = idl.find("};", open);
  return idl.substr(open + 1, close - open - 1);
}

/// Statements of an IDL block without comments and the trailing ';'.
std::vector<std::string> statements(const std::string& body) {
  std::vector<std::string> out;
  std::istringstream in(body);
  for (std::string line; std::getline(in, line);) {
    line = trim(line.substr(0, line.find("//")));
    if (line.empty() || line.back() != ';') continue;
    out.push_back(trim(line.substr(0, line.size() - 1)));
  }
  return out;
}

std::vector<Field> idlFields(const std::string& body) {
  std::vector<Field> out;
  for (const std::string& st : statements(body)) {
    auto w = words(st);
    if (w.size() < 2) continue;
    std::string type = w[0];
    for (std::size_t i = 1; i + 1 < w.size(); ++i) type += " " + w[i];
    out.push_back(Field{type, w.back()});
  }
  return out;
}

std::map<std::string, std::string> idlConstants(const std::string& body) {
  std::map<std::string, std::string> out;
  for (const std::string& st : statements(body)) {
    const auto eq = st.find('=');
    if (st.rfind("const ", 0) != 0 || eq == std::string::npos) continue;
    out[words(st.substr(0, eq)).back()] = trim(st.substr(eq + 1));
  }
  return out;
}

class PecmanMsgs : public ::testing::TestWithParam<const char*> {};

TEST_P(PecmanMsgs, MsgFileMatchesIdl) {
  const std::string name = GetParam();
  const std::string root = PECMAN_SOURCE_DIR;
  const std::string msg = readFile(root + "/shared/msg/ros/pecman_msgs/msg/" + name + ".msg");
  const std::string idl = readFile(root + "/shared/msg/idl/pecman_msgs.idl");
  ASSERT_FALSE(msg.empty()) << name << ".msg missing";
  std::vector<Field> msg_fields;
  std::map<std::string, std::string> msg_consts;
  parseMsg(msg, msg_fields, msg_consts);
  const std::string body = block(idl, "struct " + name + "_ ");
  ASSERT_FALSE(body.empty()) << "struct " << name << "_ missing in pecman_msgs.idl";
  EXPECT_EQ(idlFields(body), msg_fields);
  EXPECT_EQ(idlConstants(block(idl, "module " + name + "_Constants")), msg_consts);
  // @final right before the struct
  const auto pos = idl.find("struct " + name + "_ ");
  EXPECT_NE(idl.rfind("@final", pos), std::string::npos);
  EXPECT_LT(pos - idl.rfind("@final", pos), 20u) << name << " is not @final";
}

INSTANTIATE_TEST_SUITE_P(All, PecmanMsgs,
                         ::testing::Values("Obstacle", "ObstacleArray", "CoordCommand", "Heartbeat", "EstopState",
                                           "Wall", "MapDelta"));

TEST(PecmanMsgs, CMakeListsNamesEveryMsgFile) {
  const std::string cm = readFile(std::string(PECMAN_SOURCE_DIR) + "/shared/msg/ros/pecman_msgs/CMakeLists.txt");
  for (const char* n : {"Obstacle", "ObstacleArray", "CoordCommand", "Heartbeat", "EstopState", "Wall", "MapDelta"}) {
    EXPECT_NE(cm.find(std::string("\"msg/") + n + ".msg\""), std::string::npos) << n;
  }
}

}  // namespace
