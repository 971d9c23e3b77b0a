// ROS 2 <-> DDS names, as rmw_cyclonedds_cpp (Humble) maps them:
// topic "/robot1/scan" is DDS topic "rt/robot1/scan"; type
// "nav_msgs::msg::dds_::Path_" is ROS type "nav_msgs/msg/Path". Pure functions.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "shared/core/result.hpp"

namespace pecman::dds {

using core::Result;

/// Longest fully qualified ROS topic name rmw accepts (RMW_TOPIC_MAX_NAME_LENGTH).
inline constexpr std::size_t kMaxRosTopicLength = 247;

/// Checks a fully qualified ROS topic name: starts with '/', does not end
/// with '/', only [A-Za-z0-9_/], no "//", no token starting with a digit, at
/// most kMaxRosTopicLength characters. No '~' or '{}' substitutions.
Result<void> validateRosTopic(std::string_view ros_topic);

/// "/robot1/scan" -> "rt/robot1/scan" (error if not a valid ROS topic).
Result<std::string> ddsTopicName(std::string_view ros_topic);

/// ("robot1", "scan") -> "/robot1/scan"; ns may be "", "/" or "/robot1";
/// name must be relative ("scan", "map/updates"). Result is validated.
Result<std::string> rosTopic(std::string_view ns, std::string_view name);

/// "rt/robot1/scan" -> "/robot1/scan"; nullopt for names ROS hides (no "rt/").
std::optional<std::string> rosTopicFromDds(std::string_view dds_topic);

/// "pkg::msg::dds_::Type_" -> "pkg/msg/Type"; nullopt if not in ROS form.
std::optional<std::string> rosTypeFromDds(std::string_view dds_type);

}  // namespace pecman::dds
