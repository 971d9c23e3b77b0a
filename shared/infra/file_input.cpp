#include "shared/infra/file_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "shared/infra/text.hpp"

namespace pecman::infra {
namespace {

// Closes the descriptor on every return path.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

core::Error fileError(const std::string& path, const std::string& what) {
  return core::Error{printable(path) + ": " + what};
}

std::string openErrno(int err) {
  switch (err) {
    case ENOENT:
      return "no such file";
    case ENOTDIR:
      return "no such file (a parent is not a directory)";
    case EACCES:
      return "permission denied";
    default:
      return std::strerror(err);
  }
}

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Opens `path` without blocking and checks it is a regular file.
core::Result<std::uint64_t> openRegular(const std::string& path, int& fd_out) {
  if (path.empty()) return core::Error{"(empty file name): cannot open: no such file"};
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return fileError(path, "cannot open: " + openErrno(errno));
  fd_out = fd;
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    return fileError(path, std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    return fileError(path, std::string("cannot open: it is ") + kindOf(st.st_mode) +
                               ", expected a regular file");
  }
  return static_cast<std::uint64_t>(st.st_size);
}

// Reads up to `limit` bytes; stops early at end of file.
core::Result<std::string> readUpTo(int fd, const std::string& path, std::size_t limit) {
  std::string out;
  char buf[64 * 1024];
  while (out.size() < limit) {
    const std::size_t want = std::min(sizeof buf, limit - out.size());
    const ssize_t n = ::read(fd, buf, want);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fileError(path, std::string("read error: ") + std::strerror(errno));
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

core::Error tooLarge(const std::string& path, std::uint64_t size, std::size_t max_bytes,
                     bool exact) {
  return fileError(path, std::string("file of ") + (exact ? "" : "more than ") +
                             std::to_string(size) + " bytes is larger than the limit of " +
                             std::to_string(max_bytes) + " bytes (is this the right file?)");
}

}  // namespace

core::Result<std::string> readRegularFile(const std::string& path, std::size_t max_bytes) {
  int raw = -1;
  auto size = openRegular(path, raw);
  const Fd fd(raw);
  if (!size) return size.error();
  if (*size > max_bytes) return tooLarge(path, *size, max_bytes, true);
  // One byte more than allowed tells a file that grew (or reports size 0).
  auto text = readUpTo(fd.get(), path, max_bytes + 1);
  if (!text) return text.error();
  if (text->size() > max_bytes) return tooLarge(path, max_bytes, max_bytes, false);
  return text;
}

core::Result<FilePrefix> readRegularFilePrefix(const std::string& path, std::size_t max_bytes) {
  int raw = -1;
  auto size = openRegular(path, raw);
  const Fd fd(raw);
  if (!size) return size.error();
  auto text = readUpTo(fd.get(), path, max_bytes);
  if (!text) return text.error();
  return FilePrefix{std::move(*text), *size};
}

}  // namespace pecman::infra
