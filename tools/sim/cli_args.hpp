// CliArgs: a small, strict command-line parser for the project's tools.
//
//   CliArgs a(argc, argv, 2);              // options start after "pecman-sim plan"
//   double s = a.number("--step", 1.0);    // --step 1.5 or --step=1.5
//   auto p = a.point("--start");           // X,Y
//   a.finish();                            // unknown options -> CliError
//
// Every problem throws CliError with a message naming the option and what it
// expected; main() prints it and exits with status 2.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/core/geometry.hpp"

namespace pecman::tools {

/// A usage error. Control bytes in the message (echoed arguments) are
/// escaped (infra::printable), so an argument cannot drive the terminal.
class CliError : public std::runtime_error {
 public:
  explicit CliError(const std::string& what);
};

class CliArgs {
 public:
  CliArgs(int argc, char** argv, int first);

  bool flag(const std::string& name);                       ///< --name present (no value)
  std::optional<std::string> text(const std::string& name); ///< --name VALUE
  std::string text(const std::string& name, const std::string& fallback);
  std::string requiredText(const std::string& name);
  std::optional<double> number(const std::string& name);
  double number(const std::string& name, double fallback);
  std::optional<long long> integer(const std::string& name, long long min, long long max);
  long long integer(const std::string& name, long long fallback, long long min, long long max);
  std::optional<core::Vec2> point(const std::string& name);
  /// Comma-separated list, e.g. --strategies lazy-eager,swift.
  std::vector<std::string> list(const std::string& name, const std::vector<std::string>& fallback);
  /// Throws if an option was given that nobody asked for.
  void finish() const;

 private:
  std::optional<std::string> take(const std::string& name);
  std::map<std::string, std::optional<std::string>> opts_;
  std::map<std::string, bool> used_;
};

}  // namespace pecman::tools
