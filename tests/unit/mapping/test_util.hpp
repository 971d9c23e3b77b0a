// Helpers for the mapping tests: image writers and a temporary folder.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/unit/support/scratch_dir.hpp"

namespace pecman::mapping::test {

inline std::vector<std::uint8_t> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

/// Binary PGM (P5); samples row-major from the top, 2 bytes each if maxval > 255.
inline std::vector<std::uint8_t> pgmP5(int w, int h, int maxval, const std::vector<int>& samples,
                                       const std::string& comment = "# CREATOR: test") {
  std::string head = "P5\n" + comment + "\n" + std::to_string(w) + " " + std::to_string(h) + "\n" +
                     std::to_string(maxval) + "\n";
  std::vector<std::uint8_t> out(head.begin(), head.end());
  for (int v : samples) {
    if (maxval > 255) out.push_back(static_cast<std::uint8_t>(v >> 8));
    out.push_back(static_cast<std::uint8_t>(v & 0xff));
  }
  return out;
}

/// Plain PGM (P2), `per_line` samples per line, with a comment in the raster.
inline std::string pgmP2(int w, int h, int maxval, const std::vector<int>& samples,
                         int per_line = 7) {
  std::string s = "P2\n# plain\n" + std::to_string(w) + " " + std::to_string(h) + "\n# maxval\n" +
                  std::to_string(maxval) + "\n";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    s += std::to_string(samples[i]);
    s += (i + 1) % static_cast<std::size_t>(per_line) == 0 ? "\n" : " ";
  }
  return s;
}

/// A fresh temporary folder, removed at destruction.
using TempDir = test_support::ScratchDir;

inline void writeFile(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  ASSERT_TRUE(f.good()) << path;
}
inline void writeFile(const std::string& path, const std::string& s) {
  writeFile(path, bytes(s));
}

inline std::string realMapsDir() {
  return std::string(PECMAN_SOURCE_DIR) + "/tests/data/maps";
}

}  // namespace pecman::mapping::test
