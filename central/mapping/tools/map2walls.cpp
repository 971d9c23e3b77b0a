#include "central/mapping/tools/map2walls.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <utility>
#include <vector>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/map_loader.hpp"
#include "central/mapping/tools/preview.hpp"
#include "shared/core/walls_io.hpp"
#include "tools/sim/cli_args.hpp"

namespace pecman::mapping::tools {
namespace {

using pecman::tools::CliArgs;
using pecman::tools::CliError;

constexpr const char* kHelp =
    R"(usage: pecman-map2walls --map FILE.yaml --out FILE.walls [--png PREVIEW.png]
                        [--unknown-is-wall] [--tolerance M] [--min-length M]
                        [--closing N] [--thin] [--transform X,Y,YAW] [--png-size PX]

Reads a ROS map_server map (YAML + PGM/PNG image), extracts its walls as line
segments and writes them in the walls text format (bounds, origin, one
segment per line), in the frame given by --transform (default: the map frame).

  --unknown-is-wall   unknown cells next to free space are walls (faint maps)
  --tolerance M       polyline tolerance in metres (default 1.5 cells)
  --min-length M      drop wall blobs smaller than M metres (default 0: keep all)
  --closing N         morphological closing radius in cells (default 0: off)
  --thin              thin walls to centre lines before tracing
  --transform X,Y,YAW map frame -> output frame (metres, radians)
  --png FILE          also write a preview: the map with the walls in red
  --png-size PX       longer side of the preview (default 1200)
Exit status: 0 ok, 2 bad input, 1 cannot write an output.
)";

core::Pose2 parseTransform(const std::string& text) {
  double v[3];
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) break;
    const std::string field = text.substr(start, i < 2 ? comma - start : std::string::npos);
    const char* b = field.data();
    const char* e = b + field.size();
    if (b != e && *b == '+') ++b;
    const auto [p, ec] = std::from_chars(b, e, v[i]);
    if (ec != std::errc() || p != e || b == e || !std::isfinite(v[i])) break;
    if (i == 2) return core::Pose2{v[0], v[1], v[2]};
    start = comma + 1;
  }
  throw CliError(
      "option --transform expects X,Y,YAW (three numbers: metres, metres, radians), got '" + text +
      "'");
}

bool writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << bytes;
  f.flush();
  return static_cast<bool>(f);
}

struct Options {
  std::string map, out;
  std::optional<std::string> png;
  int png_size = 1200;
  ExtractParams extract;
};

Options parseOptions(int argc, char** argv) {
  CliArgs a(argc, argv, 1);
  Options o;
  o.map = a.requiredText("--map");
  o.out = a.requiredText("--out");
  o.png = a.text("--png");
  o.png_size = static_cast<int>(a.integer("--png-size", 1200, 16, 8000));
  o.extract.unknown_is_wall = a.flag("--unknown-is-wall");
  o.extract.tolerance = a.number("--tolerance", 0.0);
  o.extract.min_segment_length = a.number("--min-length", 0.0);
  o.extract.closing_cells = static_cast<int>(a.integer("--closing", 0, 0, 50));
  o.extract.thin = a.flag("--thin");
  if (auto t = a.text("--transform")) o.extract.transform = parseTransform(*t);
  a.finish();
  if (o.extract.tolerance < 0.0) throw CliError("option --tolerance expects a value >= 0 m");
  if (o.extract.min_segment_length < 0.0)
    throw CliError("option --min-length expects a value >= 0 m");
  return o;
}

std::string header(const Options& o, const LoadedMap& m) {
  std::ostringstream os;
  os << "# pecman-map2walls --map " << o.map
     << (o.extract.unknown_is_wall ? " --unknown-is-wall" : "") << "\n# " << m.grid.width << " x "
     << m.grid.height << " cells at " << m.grid.resolution << " m/cell; tolerance "
     << (o.extract.tolerance > 0 ? o.extract.tolerance : 1.5 * m.grid.resolution)
     << " m; transform " << o.extract.transform.x << "," << o.extract.transform.y << ","
     << o.extract.transform.yaw << "\n";
  return os.str();
}

// True when `a` and `b` name the same file (the same inode, or the same
// path once made absolute, for files that do not exist yet).
bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  const auto ca = std::filesystem::weakly_canonical(a, ec);
  const auto cb = ec ? std::filesystem::path() : std::filesystem::weakly_canonical(b, ec);
  return !ec && ca == cb;
}

// An output that would overwrite an input (or the other output): the message
// naming both, or empty when all outputs are distinct files.
std::string clobberedInput(const Options& o, const std::string& image_path) {
  std::vector<std::pair<std::string, std::string>> outs = {{"--out", o.out}};
  if (o.png) outs.emplace_back("--png", *o.png);
  const std::pair<std::string, std::string> ins[] = {{"the map (--map)", o.map},
                                                     {"the map's image", image_path}};
  for (const auto& [opt, path] : outs) {
    for (const auto& [what, in] : ins) {
      if (sameFile(path, in))
        return opt + " " + path + " is " + what + " " + in + ": refusing to overwrite an input";
    }
  }
  if (o.png && sameFile(o.out, *o.png)) return "--out and --png are the same file " + o.out;
  return "";
}

}  // namespace

int map2wallsMain(int argc, char** argv, std::ostream& out, std::ostream& err) {
  Options o;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
        out << kHelp;
        return 0;
      }
    }
    o = parseOptions(argc, argv);
  } catch (const CliError& e) {
    err << "pecman-map2walls: " << e.what() << "\n(see pecman-map2walls --help)\n";
    return 2;
  }
  auto map = loadMap(o.map);
  if (!map) {
    err << "pecman-map2walls: " << map.error().message << "\n";
    return 2;
  }
  for (const std::string& w : map->yaml.warnings) err << "pecman-map2walls: warning: " << w << "\n";
  if (const std::string clash = clobberedInput(o, map->image_path); !clash.empty()) {
    err << "pecman-map2walls: " << clash << "\n";
    return 2;
  }
  auto walls = extractWalls(map->grid, o.extract);
  if (!walls) {
    err << "pecman-map2walls: " << o.map << ": " << walls.error().message << "\n";
    return 2;
  }
  auto wall_map = toWallMap(*walls);
  if (!wall_map) {
    err << "pecman-map2walls: " << o.map << ": " << wall_map.error().message << "\n";
    return 2;
  }
  if (!writeBytes(o.out, header(o, *map) + core::formatWalls(*wall_map))) {
    err << "pecman-map2walls: " << o.out << ": cannot write the walls file\n";
    return 1;
  }
  if (o.png) {
    // The map image as background (it shows faint walls); the grid if it
    // cannot be read again.
    std::optional<MapImage> image;
    if (auto bytes = readFileBytes(map->image_path, kMaxImageFileBytes)) {
      if (auto img = decodeMapImage(*bytes, map->image_path)) image = std::move(*img);
    }
    auto png =
        renderPreview(map->grid, walls->segments,
                      PreviewParams{o.png_size, o.extract.transform, image ? &*image : nullptr});
    if (!png || !writeBytes(*o.png, std::string(png->begin(), png->end()))) {
      err << "pecman-map2walls: " << *o.png << ": cannot write the preview"
          << (png ? "" : ": " + png.error().message) << "\n";
      return 1;
    }
  }
  double length = 0.0;
  for (const auto& s : walls->segments) length += s.length();
  out << o.map << ": " << map->grid.width << " x " << map->grid.height << " cells, "
      << walls->segments.size() << " walls, " << std::fixed << std::setprecision(1) << length
      << " m of wall -> " << o.out << "\n";
  return 0;
}

}  // namespace pecman::mapping::tools
