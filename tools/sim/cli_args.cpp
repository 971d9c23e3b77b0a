#include "tools/sim/cli_args.hpp"

#include <charconv>
#include <cmath>

#include "shared/infra/text.hpp"

namespace pecman::tools {

CliError::CliError(const std::string& what) : std::runtime_error(infra::printable(what)) {}
namespace {

bool parseDouble(const std::string& s, double& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

}  // namespace

CliArgs::CliArgs(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0 || a.size() < 3) {
      throw CliError("unexpected argument '" + a + "' (options look like --name VALUE)");
    }
    std::optional<std::string> value;
    if (const auto eq = a.find('='); eq != std::string::npos) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
    } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
      value = argv[++i];
    }
    if (opts_.count(a)) throw CliError("option " + a + " given twice");
    opts_[a] = value;
  }
}

std::optional<std::string> CliArgs::take(const std::string& name) {
  used_[name] = true;
  const auto it = opts_.find(name);
  if (it == opts_.end()) return std::nullopt;
  if (!it->second) throw CliError("option " + name + " expects a value");
  return it->second;
}

bool CliArgs::flag(const std::string& name) {
  used_[name] = true;
  const auto it = opts_.find(name);
  if (it == opts_.end()) return false;
  if (it->second) throw CliError("option " + name + " takes no value, got '" + *it->second + "'");
  return true;
}

std::optional<std::string> CliArgs::text(const std::string& name) { return take(name); }

std::string CliArgs::text(const std::string& name, const std::string& fallback) {
  auto v = take(name);
  return v ? *v : fallback;
}

std::string CliArgs::requiredText(const std::string& name) {
  auto v = take(name);
  if (!v) throw CliError("missing required option " + name);
  return *v;
}

std::optional<double> CliArgs::number(const std::string& name) {
  auto v = take(name);
  if (!v) return std::nullopt;
  double d;
  if (!parseDouble(*v, d)) throw CliError("option " + name + " expects a number, got '" + *v + "'");
  return d;
}

double CliArgs::number(const std::string& name, double fallback) {
  auto v = number(name);
  return v ? *v : fallback;
}

std::optional<long long> CliArgs::integer(const std::string& name, long long min, long long max) {
  auto v = take(name);
  if (!v) return std::nullopt;
  long long n = 0;
  const char* b = v->data();
  const char* e = b + v->size();
  auto [p, ec] = std::from_chars(b, e, n);
  if (ec != std::errc() || p != e) {
    throw CliError("option " + name + " expects an integer, got '" + *v + "'");
  }
  if (n < min || n > max) {
    throw CliError("option " + name + " must be in " + std::to_string(min) + ".." +
                   std::to_string(max) + ", got " + *v);
  }
  return n;
}

long long CliArgs::integer(const std::string& name, long long fallback, long long min,
                           long long max) {
  auto v = integer(name, min, max);
  return v ? *v : fallback;
}

std::optional<core::Vec2> CliArgs::point(const std::string& name) {
  auto v = take(name);
  if (!v) return std::nullopt;
  const auto comma = v->find(',');
  double x, y;
  if (comma == std::string::npos || !parseDouble(v->substr(0, comma), x) ||
      !parseDouble(v->substr(comma + 1), y)) {
    throw CliError("option " + name + " expects X,Y (two numbers), got '" + *v + "'");
  }
  return core::Vec2(x, y);
}

std::vector<std::string> CliArgs::list(const std::string& name,
                                       const std::vector<std::string>& fallback) {
  auto v = take(name);
  if (!v) return fallback;
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= v->size()) {
    const auto comma = v->find(',', start);
    const std::string item = v->substr(start, comma == std::string::npos ? std::string::npos
                                                                           : comma - start);
    if (item.empty()) throw CliError("option " + name + " has an empty list item in '" + *v + "'");
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void CliArgs::finish() const {
  for (const auto& [name, value] : opts_) {
    if (!used_.count(name)) throw CliError("unknown option " + name);
  }
}

}  // namespace pecman::tools
