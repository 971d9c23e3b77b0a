#include "shared/perception/scan_log.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "shared/infra/file_input.hpp"

namespace pecman::perception {
namespace {

bool parseNumber(std::string_view w, double& out) {
  const char* b = w.data();
  const char* e = b + w.size();
  if (b != e && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

// Splits a line into at most `max` words (the rest is ignored by callers that check counts).
std::size_t split(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  for (std::size_t i = 0; i < line.size();) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words.size();
}

}  // namespace

core::Result<ScanLog> parseScanLog(std::string_view text, std::string_view source) {
  ScanLog log;
  core::LaserScan layout;
  std::size_t beams = 0;
  bool have_magic = false, have_beams = false;
  int line_no = 0;
  std::vector<std::string_view> w;
  while (!text.empty()) {
    ++line_no;
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    if (const auto h = line.find('#'); h != std::string_view::npos) line = line.substr(0, h);
    if (split(line, w) == 0) continue;
    const auto bad = [&](const std::string& what) {
      return core::makeError(std::string(source) + ":" + std::to_string(line_no) + ": " + what);
    };
    std::vector<double> v(w.size() - 1);
    for (std::size_t i = 1; i < w.size(); ++i) {
      if (!parseNumber(w[i], v[i - 1])) {
        return bad("expected a number, got '" + std::string(w[i]) + "'");
      }
    }
    if (!have_magic) {
      if (w[0] != "scanlog" || v.size() != 1 || v[0] != 1.0) return bad("expected 'scanlog 1' first");
      have_magic = true;
    } else if (w[0] == "beams") {
      if (v.size() != 5 || v[0] < 1 || v[0] > 100000 || v[0] != std::floor(v[0])) {
        return bad("expected 'beams N ANGLE_MIN ANGLE_INCREMENT RANGE_MIN RANGE_MAX', N in 1..100000");
      }
      beams = static_cast<std::size_t>(v[0]);
      layout.angle_min = v[1];
      layout.angle_increment = v[2];
      layout.range_min = v[3];
      layout.range_max = v[4];
      have_beams = true;
    } else if (w[0] == "scan") {
      if (!have_beams) return bad("'scan' before 'beams'");
      if (v.size() != 4 + beams) {
        return bad("expected 'scan T X Y YAW' and " + std::to_string(beams) + " ranges, got " +
                   std::to_string(v.size() >= 4 ? v.size() - 4 : 0) + " ranges");
      }
      ScanRecord r;
      r.t = v[0];
      r.sensor = core::Pose2{v[1], v[2], v[3]};
      r.scan = layout;
      r.scan.ranges.resize(beams);
      for (std::size_t i = 0; i < beams; ++i) r.scan.ranges[i] = static_cast<float>(v[4 + i]);
      log.scans.push_back(std::move(r));
    } else if (w[0] == "truth") {
      if (v.size() != 7 || v[1] < 0 || v[1] != std::floor(v[1])) {
        return bad("expected 'truth T ID X Y VX VY RADIUS'");
      }
      TruthRecord r;
      r.t = v[0];
      r.obstacle.id = static_cast<std::uint32_t>(v[1]);
      r.obstacle.pos = core::Vec2(v[2], v[3]);
      r.obstacle.vel = core::Vec2(v[4], v[5]);
      r.obstacle.radius = v[6];
      log.truth.push_back(r);
    } else {
      return bad("unknown record '" + std::string(w[0]) + "' (expected beams, scan or truth)");
    }
  }
  if (!have_magic) return core::makeError(std::string(source) + ": empty scan log");
  return log;
}

core::Result<ScanLog> loadScanLog(const std::string& path) {
  auto text = infra::readRegularFile(path, kMaxScanLogBytes);
  if (!text) return text.error();
  return parseScanLog(*text, path);
}

std::string formatScanLog(const ScanLog& log, int decimals, std::string_view header_comment) {
  std::string out;
  char buf[128];
  for (std::size_t i = 0; i < header_comment.size();) {
    const auto nl = header_comment.find('\n', i);
    const auto line = header_comment.substr(i, nl == std::string_view::npos ? nl : nl - i);
    out += "# ";
    out += line;
    out += '\n';
    if (nl == std::string_view::npos) break;
    i = nl + 1;
  }
  out += "scanlog 1\n";
  if (log.scans.empty()) return out;
  const core::LaserScan& l = log.scans.front().scan;
  std::snprintf(buf, sizeof buf, "beams %zu %.17g %.17g %.17g %.17g\n", l.ranges.size(), l.angle_min,
                l.angle_increment, l.range_min, l.range_max);
  out += buf;
  std::size_t ti = 0;
  for (const ScanRecord& s : log.scans) {
    for (; ti < log.truth.size() && log.truth[ti].t <= s.t; ++ti) {
      const auto& o = log.truth[ti].obstacle;
      std::snprintf(buf, sizeof buf, "truth %.3f %u %.4f %.4f %.4f %.4f %.3f\n", log.truth[ti].t, o.id,
                    o.pos.x(), o.pos.y(), o.vel.x(), o.vel.y(), o.radius);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "scan %.3f %.4f %.4f %.5f", s.t, s.sensor.x, s.sensor.y, s.sensor.yaw);
    out += buf;
    for (float r : s.scan.ranges) {
      std::snprintf(buf, sizeof buf, " %.*f", decimals, static_cast<double>(r));
      out += buf;
    }
    out += '\n';
  }
  return out;
}

}  // namespace pecman::perception
