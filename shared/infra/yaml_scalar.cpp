#include "shared/infra/yaml_scalar.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace pecman::infra {
namespace {

// `s` is `word` in lower case, Capitalised ("Word") or UPPER case.
bool spelled(std::string_view s, std::string_view word) {
  if (s.size() != word.size() || s.empty()) return false;
  bool lower = true, upper = true, capital = true;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char w = word[i];
    const char u = (w >= 'a' && w <= 'z') ? static_cast<char>(w - 'a' + 'A') : w;
    lower = lower && s[i] == w;
    upper = upper && s[i] == u;
    capital = capital && s[i] == (i == 0 ? u : w);
  }
  return lower || upper || capital;
}

// Splits an optional sign off `s`; false for a second sign ("+-1").
bool takeSign(std::string_view& s, bool& negative) {
  negative = false;
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) {
    negative = s.front() == '-';
    s.remove_prefix(1);
  }
  return !s.empty() && s.front() != '+' && s.front() != '-';
}

template <class T>
std::optional<T> digits(std::string_view s, int base) {
  T v{};
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v, base);
  if (s.empty() || ec != std::errc() || p != end) return std::nullopt;
  return v;
}

// The magnitude of an unsigned whole number (no sign) in `base` 10/16/8.
std::optional<unsigned long long> magnitude(std::string_view s) {
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) base = 16;
  if (s.size() > 2 && s[0] == '0' && s[1] == 'o') base = 8;
  if (base != 10) s.remove_prefix(2);
  return digits<unsigned long long>(s, base);
}

}  // namespace

std::optional<double> yamlNumber(std::string_view s) {
  bool negative = false;
  if (!takeSign(s, negative)) return std::nullopt;
  if (s == ".inf" || s == ".Inf" || s == ".INF") {
    return negative ? -std::numeric_limits<double>::infinity()
                    : std::numeric_limits<double>::infinity();
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  // from_chars alone would also take "inf", "nan", "infinity".
  if (!(std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '.')) return std::nullopt;
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v, std::chars_format::general);
  if (ec != std::errc() || p != end) return std::nullopt;
  return negative ? -v : v;
}

std::optional<long long> yamlInteger(std::string_view s) {
  bool negative = false;
  if (!takeSign(s, negative)) return std::nullopt;
  const auto m = magnitude(s);
  constexpr auto kMax = static_cast<unsigned long long>(std::numeric_limits<long long>::max());
  if (!m || *m > kMax + (negative ? 1 : 0)) return std::nullopt;
  if (negative) return *m == kMax + 1 ? std::numeric_limits<long long>::min() : -static_cast<long long>(*m);
  return static_cast<long long>(*m);
}

std::optional<std::uint64_t> yamlUnsigned(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '-' || s.front() == '+') return std::nullopt;
  const auto m = magnitude(s);
  if (!m) return std::nullopt;
  return static_cast<std::uint64_t>(*m);
}

std::optional<bool> yamlBool(std::string_view s) {
  for (const char* t : {"true", "yes", "on", "y"}) {
    if (spelled(s, t)) return true;
  }
  for (const char* f : {"false", "no", "off", "n"}) {
    if (spelled(s, f)) return false;
  }
  return std::nullopt;
}

}  // namespace pecman::infra
