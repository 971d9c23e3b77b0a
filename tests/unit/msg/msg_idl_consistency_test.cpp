// The ROS interface package (shared/msg/ros/pecman_msgs/msg/*.msg) and our IDL
// (shared/msg/idl/pecman_msgs.idl) must describe the same wire layout: XCDR1
// @final carries no names, and ROS matches only on the type name, so a field
// order or type difference would silently garble samples for ROS users.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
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

/// Fields and constants ("NAME=value") of a .msg file.
void parseMsg(const std::string& text, std::vector<Field>& fields, std::map<std::string, std::string>& consts) {
  std::istringstream in(text);
  std::string line;
  const std::regex constant(R"(^\s*(\w+)\s+([A-Z][A-Z0-9_]*)\s*=\s*(\S+))");
  const std::regex field(R"(^\s*([\w/\[\]]+)\s+([a-z]\w*)\s*$)");
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::smatch m;
    if (std::regex_search(line, m, constant)) {
      consts[m[2]] = m[3];
    } else if (std::regex_match(line, m, field)) {
      fields.push_back(Field{idlTypeOfMsg(m[1]), m[2]});
    }
  }
}

/// Body of `struct <name>_ { ... };` and of `module <name>_Constants { ... };`.
std::string block(const std::string& idl, const std::string& head) {
  const auto start = idl.find(head);
  if (start == std::string::npos) return "";
  const auto open = idl.find('{', start);
  const auto close = idl.find("};", open);
  return idl.substr(open + 1, close - open - 1);
}

std::vector<Field> idlFields(const std::string& body) {
  std::vector<Field> out;
  std::istringstream in(body);
  std::string line;
  const std::regex member(R"(^\s*(.+?)\s+(\w+)\s*;)");
  while (std::getline(in, line)) {
    line = line.substr(0, line.find("//"));
    std::smatch m;
    if (std::regex_search(line, m, member)) {
      std::string type = m[1];
      type = std::regex_replace(type, std::regex(R"(\s+)"), " ");
      type = std::regex_replace(type, std::regex(R"(^(\w+)::msg::dds_::)"), "$1::msg::dds_::");
      out.push_back(Field{type, m[2]});
    }
  }
  return out;
}

std::map<std::string, std::string> idlConstants(const std::string& body) {
  std::map<std::string, std::string> out;
  std::istringstream in(body);
  std::string line;
  const std::regex c(R"(const\s+.+\s+(\w+)\s*=\s*(\w+)\s*;)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, c)) out[m[1]] = m[2];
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
