// Reading a user-named input file: regular files only, a size cap, one error
// wording for every loader.
//
// Every file a user hands a program (configs, map YAML and images, walls
// files, schedules) is read through readRegularFile. It never blocks and
// never reads more than max_bytes + 1 bytes:
//   - the file is opened with O_NONBLOCK, so a FIFO without a writer does
//     not block the open; fstat() on the open descriptor then refuses
//     anything that is not a regular file (FIFO, character or block device
//     such as /dev/zero, directory, socket): no check-then-open race;
//   - a file larger than max_bytes (by its size, or because it grows while
//     being read, or a /proc-style file reporting size 0) is refused.
// Messages (printable: control bytes in the path are escaped):
//   <path>: cannot open: no such file
//   <path>: cannot open: it is a directory, expected a regular file
//   <path>: cannot open: it is a FIFO (named pipe), expected a regular file
//   <path>: file of 2147483648 bytes is larger than the limit of 1048576 bytes
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "shared/core/result.hpp"

namespace pecman::infra {

/// The whole content of the regular file `path`, at most `max_bytes` bytes.
core::Result<std::string> readRegularFile(const std::string& path, std::size_t max_bytes);

/// The first at most `max_bytes` bytes of the regular file `path` (a larger
/// file is not an error) and its total size: for formats whose header is
/// checked before the whole file is read.
struct FilePrefix {
  std::string bytes;
  std::uint64_t file_size = 0;
};
core::Result<FilePrefix> readRegularFilePrefix(const std::string& path, std::size_t max_bytes);

}  // namespace pecman::infra
