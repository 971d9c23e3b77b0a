// Fuzz target trials_csv: the campaign's trials.csv reader (pecman-sim
// campaign --resume, the summary and the figures read it back), as it is in
// tools/sim/campaign/trial_table.hpp:
//   core::Result<std::vector<TrialRow>> readCsv(const std::string& path, bool* dropped_partial);
//   core::Result<TrialRow> parseCsv(const std::string& line);
//   std::string toCsv(const TrialRow& r);
//
// Input: the bytes of a trials.csv file. readCsv takes a path, so the bytes
// go to a memfd (no disk) read through /proc/self/fd/N; the whole input is
// also given to parseCsv as one line.
// Properties: never crashes or throws;
//   - readCsv's errors start with "<path>:<line>: " (a line of the input);
//     parseCsv's errors name the column count or a column of csvHeader();
//   - an accepted file has the header as its first line when it has a
//     complete line, one row per non-empty complete line after it, and
//     reports a partial last line exactly when the input does not end in
//     a newline (the rows before it are kept);
//   - every accepted row round-trips: toCsv(row) parses back to the same
//     key and formats to the same text again.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <string_view>

#include "tests/fuzz/fuzz_target.hpp"
#include "tools/sim/campaign/trial_table.hpp"

namespace {

using namespace pecman::sim::campaign;
using pecman::fuzz::fuzzCheck;

/// The memfd the input is written to, and its /proc path (made once).
struct MemFile {
  int fd = -1;
  std::string path;
  MemFile() {
    fd = memfd_create("trials.csv", 0);
    fuzzCheck(fd >= 0, "memfd_create failed (harness)");
    path = "/proc/self/fd/" + std::to_string(fd);
  }
  void write(std::string_view bytes) const {
    fuzzCheck(ftruncate(fd, 0) == 0, "ftruncate failed (harness)");
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n =
          pwrite(fd, bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
      fuzzCheck(n > 0, "pwrite failed (harness)");
      done += static_cast<std::size_t>(n);
    }
  }
};

bool namesAColumn(const std::string& msg) {
  if (msg.rfind("expected 21 columns, got ", 0) == 0) return true;
  const std::string prefix = "bad value in column ";
  if (msg.rfind(prefix, 0) != 0) return false;
  const std::string col = msg.substr(prefix.size());
  const std::string header = "," + csvHeader() + ",";
  return !col.empty() && col.find(',') == std::string::npos &&
         header.find("," + col + ",") != std::string::npos;
}

void checkRoundTrip(const TrialRow& row) {
  const std::string line = toCsv(row);
  const auto back = parseCsv(line);
  fuzzCheck(back.ok(), "toCsv output of an accepted row does not parse");
  fuzzCheck(back->key == row.key, "the trial key does not round-trip");
  fuzzCheck(toCsv(*back) == line, "toCsv is not stable");
}

/// How many lines of `text` are complete (end in '\n'), and how many of those
/// after line 1 are non-empty (the rows readCsv must return).
struct LineCount {
  std::size_t complete = 0;
  std::size_t rows = 0;
};
LineCount countLines(std::string_view text) {
  LineCount c;
  std::size_t pos = 0;
  for (std::size_t nl = text.find('\n'); nl != std::string_view::npos; nl = text.find('\n', pos)) {
    if (++c.complete > 1 && nl > pos) ++c.rows;
    pos = nl + 1;
  }
  return c;
}

void checkError(const std::string& msg, const std::string& path, std::size_t lines) {
  fuzzCheck(msg.rfind(path + ":", 0) == 0, "readCsv error does not name the file");
  const char* p = msg.c_str() + path.size() + 1;
  char* end = nullptr;
  const unsigned long line = std::strtoul(p, &end, 10);
  fuzzCheck(end != p && line >= 1 && line <= lines && std::string_view(end).rfind(": ", 0) == 0,
            "readCsv error does not name a line of the input");
  const std::string what = end + 2;
  if (line > 1) fuzzCheck(namesAColumn(what), "readCsv row error names no column");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const MemFile file;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  file.write(text);
  bool dropped = false;
  const auto rows = readCsv(file.path, &dropped);
  const LineCount lines = countLines(text);
  if (!rows) {
    checkError(rows.error().message, file.path, lines.complete);
  } else {
    fuzzCheck(dropped == (!text.empty() && text.back() != '\n'), "partial last line misreported");
    if (lines.complete > 0) {
      fuzzCheck(text.substr(0, csvHeader().size() + 1) == csvHeader() + "\n",
                "accepted a file without the header");
    }
    fuzzCheck(rows->size() == lines.rows, "row count != non-empty complete lines after the header");
    for (const TrialRow& r : *rows) checkRoundTrip(r);
  }
  const auto one = parseCsv(std::string(text));
  if (!one) {
    fuzzCheck(namesAColumn(one.error().message), "parseCsv error names no column");
  } else {
    checkRoundTrip(*one);
  }
  return 0;
}
