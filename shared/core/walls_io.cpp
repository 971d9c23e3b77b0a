#include "shared/core/walls_io.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"

namespace pecman::core {
namespace {

// Largest accepted walls file [bytes] (~1.5 million walls).
constexpr std::size_t kMaxWallsFileBytes = std::size_t{64} << 20;

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// Parses a finite double; the whole field must be consumed.
bool parseNumber(std::string_view field, double& out) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

class Parser {
 public:
  Parser(std::string_view source, double cell) : source_(source), cell_(cell) {}

  Error fail(std::size_t line, const std::string& what) const {
    std::ostringstream os;
    os << source_ << ":" << line << ": " << what;
    return Error{os.str()};
  }

  // Parses `count` numbers from fields[first..]; on failure returns the bad field index.
  std::optional<std::size_t> numbers(const std::vector<std::string_view>& fields, std::size_t first,
                                     double* out, std::size_t count) const {
    for (std::size_t k = 0; k < count; ++k) {
      if (!parseNumber(fields[first + k], out[k])) return first + k;
    }
    return std::nullopt;
  }

  Result<WallMap> run(std::string_view text) {
    std::optional<WallMap> map;
    bool origin_allowed = false;
    double bounds_wh[2] = {0.0, 0.0};
    std::size_t line_no = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      std::size_t nl = text.find('\n', pos);
      if (nl == std::string_view::npos) nl = text.size();
      std::string_view line = text.substr(pos, nl - pos);
      pos = nl + 1;
      ++line_no;
      if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      const auto fields = splitFields(line);
      if (fields.empty()) {
        if (nl == text.size()) break;
        continue;
      }
      if (!map) {
        if (fields[0] != "bounds") {
          return fail(line_no, "expected 'bounds W H' (map size in metres) before any wall, got '" +
                                   std::string(fields[0]) + "'");
        }
        if (fields.size() != 3) {
          return fail(line_no, "expected 'bounds W H' with 2 numbers, got " +
                                   std::to_string(fields.size() - 1));
        }
        if (auto bad = numbers(fields, 1, bounds_wh, 2)) {
          return fail(line_no, "expected a finite number for bounds, got '" +
                                   std::string(fields[*bad]) + "'");
        }
        if (!(bounds_wh[0] > 0.0) || !(bounds_wh[1] > 0.0) || bounds_wh[0] > kMaxMapExtent ||
            bounds_wh[1] > kMaxMapExtent) {
          return fail(line_no, "expected bounds W H with 0 < W, H <= 100000 m");
        }
        map.emplace(Box{Vec2(0, 0), Vec2(bounds_wh[0], bounds_wh[1])}, cell_);
        origin_allowed = true;
        continue;
      }
      if (fields[0] == "bounds") return fail(line_no, "'bounds' given twice");
      if (fields[0] == "origin") {
        if (!origin_allowed) return fail(line_no, "'origin X Y' must directly follow 'bounds'");
        double xy[2];
        if (fields.size() != 3) return fail(line_no, "expected 'origin X Y' with 2 numbers");
        if (auto bad = numbers(fields, 1, xy, 2)) {
          return fail(line_no, "expected a finite number for origin, got '" +
                                   std::string(fields[*bad]) + "'");
        }
        if (std::abs(xy[0]) > kMaxMapOrigin || std::abs(xy[1]) > kMaxMapOrigin) {
          return fail(line_no, "expected origin X Y with |X|, |Y| <= 1000000 m");
        }
        map.emplace(Box{Vec2(xy[0], xy[1]), Vec2(xy[0] + bounds_wh[0], xy[1] + bounds_wh[1])},
                    cell_);
        origin_allowed = false;
        continue;
      }
      origin_allowed = false;
      if (fields.size() != 4) {
        return fail(line_no, "expected a wall 'x1 y1 x2 y2' (4 numbers), got " +
                                 std::to_string(fields.size()) + " field" +
                                 (fields.size() == 1 ? "" : "s"));
      }
      double v[4];
      if (auto bad = numbers(fields, 0, v, 4)) {
        return fail(line_no, "expected a finite number, got '" + std::string(fields[*bad]) + "'");
      }
      auto added = map->addWall(Segment{Vec2(v[0], v[1]), Vec2(v[2], v[3])});
      if (!added) return fail(line_no, added.error().message);
      if (nl == text.size()) break;
    }
    if (!map) return fail(line_no, "expected 'bounds W H' but the input has no bounds line");
    return std::move(*map);
  }

 private:
  std::string_view source_;
  double cell_;
};

}  // namespace

Result<WallMap> parseWalls(std::string_view text, std::string_view source, double cell_size) {
  // A UTF-8 byte order mark (editors on Windows write one) is not a field.
  auto map = Parser(source, cell_size).run(infra::stripBom(text));
  if (!map) return infra::printableError(map.error());
  return map;
}

Result<WallMap> loadWallsFile(const std::string& path, double cell_size) {
  // Regular files only, at most kMaxWallsFileBytes: a FIFO or /dev/zero is
  // refused, never read.
  auto text = infra::readRegularFile(path, kMaxWallsFileBytes);
  if (!text) return text.error();
  return parseWalls(*text, path, cell_size);
}

std::string formatWalls(const WallMap& map) {
  std::ostringstream os;
  os << std::setprecision(17);
  const Box& b = map.bounds();
  os << "bounds " << b.width() << " " << b.height() << "\n";
  if (b.min.x() != 0.0 || b.min.y() != 0.0) os << "origin " << b.min.x() << " " << b.min.y() << "\n";
  for (const Segment& s : map.walls()) {
    os << s.a.x() << " " << s.a.y() << " " << s.b.x() << " " << s.b.y() << "\n";
  }
  return os.str();
}

Result<void> saveWallsFile(const WallMap& map, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return makeError(path + ": cannot open for writing");
  out << formatWalls(map);
  out.flush();
  if (!out) return makeError(path + ": write error");
  return {};
}

}  // namespace pecman::core
