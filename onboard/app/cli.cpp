#include "onboard/app/cli.hpp"

namespace pecman::onboard::app {

const char* const kUsage =
    "usage: pecman-onboard --config FILE [--robot NAME] [--log-level L] [--check-config]\n"
    "  --config FILE     onboard YAML configuration (e.g. /etc/pecman/onboard.yaml)\n"
    "  --robot NAME      robot name, overrides robot.name; \"{robot}\" in frames,\n"
    "                    topics.namespace and can.bus follows it\n"
    "  --log-level L     error, warn, info (default) or debug\n"
    "  --check-config    validate the configuration, print a summary and exit\n"
    "  --help, --version\n"
    "Signals: SIGINT/SIGTERM stop (zero velocity first), SIGUSR1 requests an e-stop reset.\n";

core::Result<CliOptions> parseCli(const std::vector<std::string>& args) {
  CliOptions o;
  bool have_config = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string a = args[i];
    std::optional<std::string> inline_value;
    if (const auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      inline_value = a.substr(eq + 1);
      a = a.substr(0, eq);
    }
    const auto value = [&](const char* what) -> core::Result<std::string> {
      if (inline_value) return *inline_value;
      if (i + 1 >= args.size()) return core::makeError(a + ": expected " + what);
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--version") {
      o.version = true;
    } else if (a == "--check-config") {
      o.check_config = true;
    } else if (a == "--config") {
      auto v = value("a YAML file");
      if (!v) return v.error();
      if (v->empty()) return core::makeError("--config: expected a YAML file, got ''");
      o.config = *v;
      have_config = true;
    } else if (a == "--robot") {
      auto v = value("a robot name (e.g. robot2)");
      if (!v) return v.error();
      o.robot = *v;
    } else if (a == "--log-level") {
      auto v = value("error, warn, info or debug");
      if (!v) return v.error();
      auto l = parseLogLevel(*v);
      if (!l) return core::makeError("--log-level: " + l.error().message);
      o.log_level = *l;
    } else {
      return core::makeError("unknown argument '" + args[i] + "'");
    }
  }
  if (!have_config && !o.help && !o.version) return core::makeError("--config FILE is required");
  return o;
}

}  // namespace pecman::onboard::app
