// Command line of pecman-onboard:
//   pecman-onboard --config FILE [--robot NAME] [--log-level L] [--check-config]
// Pure parsing (unit-tested); main.cpp acts on the result.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "onboard/app/config.hpp"
#include "shared/core/result.hpp"

namespace pecman::onboard::app {

struct CliOptions {
  std::string config;                ///< --config FILE (required unless --help/--version)
  std::optional<std::string> robot;  ///< --robot NAME: overrides robot.name ("{robot}" templates follow)
  LogLevel log_level = LogLevel::kInfo;
  bool check_config = false;  ///< validate, print the summary, exit 0
  bool help = false;
  bool version = false;
};

extern const char* const kUsage;

/// argv[0] is skipped. "--opt VALUE" and "--opt=VALUE" are accepted.
/// Errors name the option and what it expected.
core::Result<CliOptions> parseCli(const std::vector<std::string>& args);

}  // namespace pecman::onboard::app
