// ScratchDir: a fresh temporary folder for file-input tests (removed at
// destruction), with helpers for the inputs that must be refused: FIFOs.
// Header-only, test-only.
#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace pecman::test_support {

class ScratchDir {
 public:
  ScratchDir() {
    std::string t = (std::filesystem::temp_directory_path() / "pecman-test-XXXXXX").string();
    EXPECT_NE(mkdtemp(t.data()), nullptr);
    dir_ = t;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  /// Writes `text` to `name` (binary, truncating); returns the path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = file(name);
    std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
    return p;
  }
  /// A FIFO with no writer: a blocking open() of it never returns.
  std::string fifo(const std::string& name) const {
    const std::string p = file(name);
    EXPECT_EQ(mkfifo(p.c_str(), 0600), 0) << p;
    return p;
  }
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

/// Expects `load(path)` (a loader returning a core::Result) to refuse
/// /dev/zero and a FIFO without a writer, with infra::readRegularFile's
/// messages after `prefix` (for loaders that name their key first). It
/// returns at all only because nothing blocks on the FIFO.
template <class Load>
void expectDevicesAndFifosRefused(Load load, const std::string& prefix = "") {
  const auto z = load(std::string("/dev/zero"));
  ASSERT_FALSE(z.ok());
  EXPECT_EQ(z.error().message,
            prefix + "/dev/zero: cannot open: it is a character device, expected a regular file");
  ScratchDir d;
  const std::string fifo = d.fifo("input");
  const auto f = load(fifo);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().message,
            prefix + fifo + ": cannot open: it is a FIFO (named pipe), expected a regular file");
}

}  // namespace pecman::test_support
