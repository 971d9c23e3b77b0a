// Scalar text -> number / boolean, the one conversion every YAML reader uses
// (onboard, world and central configs, map YAML). Each returns nullopt for
// text it does not accept; the reader words the error.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace pecman::infra {

/// A number: decimal ("-1.5", "+2", "1e3", ".5", "5."), or YAML's
/// ".inf" / "+.inf" / "-.inf" / ".nan" (as .inf .Inf .INF, .nan .NaN .NAN).
/// Infinities and NaN are returned (readers that need a finite number
/// refuse them); hex floats, "inf" / "nan" and surrounding spaces are not
/// accepted.
std::optional<double> yamlNumber(std::string_view s);

/// A whole number: an optional sign, then decimal digits ("007" is 7), or
/// 0x hex / 0o octal digits. nullopt when out of range of long long.
std::optional<long long> yamlInteger(std::string_view s);

/// A whole number >= 0 as yamlInteger, in the uint64 range.
std::optional<std::uint64_t> yamlUnsigned(std::string_view s);

/// true / yes / on / y and false / no / off / n, each in lower, Capitalised
/// or UPPER case ("True", "YES"), as yaml-cpp read booleans.
std::optional<bool> yamlBool(std::string_view s);

}  // namespace pecman::infra
