// readRegularFile: regular files only (no FIFO, device or directory, and
// never a blocking open), a size cap, one message wording; printable().
#include <gtest/gtest.h>

#include <string>

#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"
#include "tests/unit/support/scratch_dir.hpp"

namespace pecman::infra {
namespace {

using Scratch = pecman::test_support::ScratchDir;

TEST(FileInput, ReadsARegularFileWhole) {
  Scratch s;
  const std::string p = s.write("a.txt", std::string("one\0two", 7));
  auto r = readRegularFile(p, 7);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(*r, std::string("one\0two", 7));
}

TEST(FileInput, MissingFileAndDirectoryAreNamed) {
  Scratch s;
  auto none = readRegularFile(s.file("none.yaml"), 100);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message, s.file("none.yaml") + ": cannot open: no such file");
  auto dir = readRegularFile(s.file(""), 100);
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.error().message.find(": cannot open: it is a directory, expected a regular file"),
            std::string::npos)
      << dir.error().message;
}

TEST(FileInput, CharacterDeviceIsRefusedWithoutReading) {
  // /dev/zero never ends: read "whole" it grew the process to 1.8 GB (issue 14).
  auto r = readRegularFile("/dev/zero", 1 << 20);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "/dev/zero: cannot open: it is a character device, expected a regular file");
}

TEST(FileInput, FifoWithoutWriterIsRefusedWithoutBlocking) {
  Scratch s;
  const std::string p = s.fifo("pipe");
  // A blocking open() of a FIFO waits for a writer forever; this returns.
  auto r = readRegularFile(p, 100);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            p + ": cannot open: it is a FIFO (named pipe), expected a regular file");
}

TEST(FileInput, FileLargerThanTheCapIsRefusedBySize) {
  Scratch s;
  const std::string p = s.write("big", std::string(101, 'x'));
  auto r = readRegularFile(p, 100);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, p + ": file of 101 bytes is larger than the limit of 100 bytes "
                                   "(is this the right file?)");
  EXPECT_TRUE(readRegularFile(p, 101).ok());
}

TEST(FileInput, ProcFileReportingSizeZeroIsCappedWhileReading) {
  // /proc files report st_size 0 and have content: the cap holds while reading.
  auto r = readRegularFile("/proc/self/maps", 8);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("more than 8 bytes is larger than the limit of 8 bytes"),
            std::string::npos)
      << r.error().message;
}

TEST(FileInput, PrefixReadsTheHeaderOfALargeFileOnly) {
  Scratch s;
  const std::string p = s.write("img", "P5 4 4 255\n" + std::string(1000, 'x'));
  auto r = readRegularFilePrefix(p, 11);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->bytes, "P5 4 4 255\n");
  EXPECT_EQ(r->file_size, 1011u);
  EXPECT_FALSE(readRegularFilePrefix("/dev/zero", 11).ok());
}

TEST(FileInput, ControlBytesInThePathAreEscaped) {
  auto r = readRegularFile("/nonexistent/\x1b[2Jx", 10);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "/nonexistent/\\x1b[2Jx: cannot open: no such file");
}

TEST(Printable, EscapesControlBytesKeepsUtf8AndCaps) {
  EXPECT_EQ(printable("a\tb\r\n\x7f"
                      "c"),
            "a\\x09b\\x0d\\x0a\\x7f"
            "c");
  EXPECT_EQ(printable("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_EQ(printable("abcdef", 3), "abc...");
}

TEST(Printable, StripBomRemovesOnlyALeadingMark) {
  EXPECT_EQ(stripBom("\xEF\xBB\xBF"
                     "bounds 1 1"),
            "bounds 1 1");
  EXPECT_EQ(stripBom("bounds \xEF\xBB\xBF"), "bounds \xEF\xBB\xBF");
}

}  // namespace
}  // namespace pecman::infra
