// Untrusted text in messages and text-format helpers.
//
// Anything read from a user file (a key, a value, a path, libyaml's own
// message about it) may hold control bytes: an escape sequence would be
// interpreted by the terminal that shows the error. printable() is applied
// to every loader's error message before it leaves the loader.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "shared/core/result.hpp"

namespace pecman::infra {

/// `s` with every byte < 0x20 (tab included) and 0x7f written as \xNN and at
/// most `max_bytes` bytes kept (then "..."). Bytes >= 0x80 are kept, so
/// UTF-8 text stays readable.
std::string printable(std::string_view s, std::size_t max_bytes = 4096);

/// The same error with printable(message).
core::Error printableError(const core::Error& e);

/// `text` without a leading UTF-8 byte order mark (EF BB BF).
std::string_view stripBom(std::string_view text);

}  // namespace pecman::infra
