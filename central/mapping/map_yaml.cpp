#include "central/mapping/map_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "shared/infra/text.hpp"
#include "shared/infra/yaml_document.hpp"
#include "shared/infra/yaml_scalar.hpp"

namespace pecman::mapping {
namespace {

core::Error fail(std::string_view source, int line, const std::string& what) {
  std::ostringstream os;
  os << source;
  if (line > 0) os << ":" << line;
  os << ": " << what;
  return infra::printableError(core::Error{os.str()});
}

constexpr const char* kKnownKeys[] = {"image",           "resolution",  "origin", "negate",
                                      "occupied_thresh", "free_thresh", "mode"};

// Levenshtein distance, for "did you mean" on unknown keys (keys are short).
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The known key `key` is probably a typo of (distance <= 2), or nullptr.
const char* nearKnownKey(std::string_view key) {
  if (key.size() > 64) return nullptr;
  for (const char* k : kKnownKeys) {
    if (editDistance(key, k) <= 2) return k;
  }
  return nullptr;
}

// Line of a node (1-based); null values have no useful mark: the fallback
// (the key's line) is used for them.
int lineOf(const infra::YamlNode& node, int fallback) {
  if (node.isNull()) return fallback;
  return node.line() > 0 ? node.line() : fallback;
}

// Strict number: the whole scalar, finite (infra::yamlNumber spellings).
bool toNumber(std::string_view s, double& out) {
  const auto v = infra::yamlNumber(s);
  if (!v || !std::isfinite(*v)) return false;
  out = *v;
  return true;
}

std::string shown(const infra::YamlNode& node) {
  if (node.isNull()) return "nothing";
  if (node.isScalar()) return "'" + node.text() + "'";
  if (node.isSequence()) return "a list";
  return "a mapping";
}

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  core::Result<MapYaml> read(const infra::YamlNode& doc) {
    if (!doc.isMap()) {
      return fail(source_, lineOf(doc, 1),
                  "expected a mapping of map_server keys (image, resolution, origin, ...), got " +
                      shown(doc));
    }
    std::map<std::string, int> seen;  // key -> line (infra::parseYaml refused duplicates)
    for (std::size_t i = 0; i < doc.size(); ++i) {
      const infra::YamlNode k = doc.key(i);
      const std::string key = k.isScalar() ? k.text() : std::string("?");
      const int line = lineOf(k, 1);
      if (!isKnown(key)) {
        if (auto bad = unknownKey(key, line)) return *bad;
        continue;
      }
      seen.emplace(key, line);
      if (auto bad = readKey(key, doc.value(i), line)) return *bad;
    }
    for (const char* required : {"image", "resolution", "origin"}) {
      if (!seen.count(required)) return missing(required);
    }
    if (!(out_.occupied_thresh > out_.free_thresh)) {
      std::ostringstream os;
      os << "key 'occupied_thresh': expected a value greater than free_thresh (" << out_.free_thresh
         << "), got " << out_.occupied_thresh;
      return fail(source_, seen.count("occupied_thresh") ? seen["occupied_thresh"] : 0, os.str());
    }
    return out_;
  }

 private:
  static bool isKnown(const std::string& key) {
    for (const char* k : kKnownKeys) {
      if (key == k) return true;
    }
    return false;
  }

  // A typo of a known key is an error (its default would be used silently);
  // any other key is kept as a warning (other tools add their own keys).
  std::optional<core::Error> unknownKey(const std::string& key, int line) {
    if (const char* near = nearKnownKey(key)) {
      return fail(
          source_, line,
          "unknown key '" + key + "' (did you mean '" + near + "'? its default would be used)");
    }
    out_.warnings.push_back(fail(source_, line, "unknown key '" + key + "' ignored").message);
    return std::nullopt;
  }

  core::Error missing(const std::string& key) const {
    const char* what = key == "image"        ? "the image file name"
                       : key == "resolution" ? "metres per cell"
                                             : "[x, y, yaw] of the bottom-left cell corner";
    return fail(source_, 0, "missing required key '" + key + "' (" + what + ")");
  }

  std::optional<core::Error> readKey(const std::string& key, const infra::YamlNode& v, int line) {
    if (key == "image") return readImage(v, line);
    if (key == "resolution") return readResolution(v, line);
    if (key == "origin") return readOrigin(v, line);
    if (key == "negate") return readNegate(v, line);
    if (key == "mode") return readMode(v, line);
    return readThreshold(key, v, line,
                         key == "occupied_thresh" ? out_.occupied_thresh : out_.free_thresh);
  }

  std::optional<core::Error> number(const std::string& what, const infra::YamlNode& v, int line,
                                    double& out) const {
    if (!v.isScalar() || !toNumber(v.text(), out)) {
      return fail(source_, lineOf(v, line), what + ": expected a finite number, got " + shown(v));
    }
    return std::nullopt;
  }

  std::optional<core::Error> readImage(const infra::YamlNode& v, int line) {
    if (!v.isScalar() || v.text().empty()) {
      return fail(source_, lineOf(v, line),
                  "key 'image': expected the image file name, got " + shown(v));
    }
    out_.image = v.text();
    out_.image_line = line;
    return std::nullopt;
  }

  std::optional<core::Error> readResolution(const infra::YamlNode& v, int line) {
    if (auto bad = number("key 'resolution'", v, line, out_.resolution)) return bad;
    if (!(out_.resolution > 0.0) || out_.resolution > kMaxResolution) {
      return fail(source_, lineOf(v, line),
                  "key 'resolution': expected metres per cell in (0, 1000], got " + shown(v));
    }
    return std::nullopt;
  }

  std::optional<core::Error> readOrigin(const infra::YamlNode& v, int line) {
    if (!v.isSequence() || v.size() != 3) {
      const std::string got =
          v.isSequence() ? std::to_string(v.size()) + " element" + (v.size() == 1 ? "" : "s")
                         : shown(v);
      return fail(source_, lineOf(v, line),
                  "key 'origin': expected [x, y, yaw] (3 numbers), got " + got);
    }
    double xyz[3];
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string what = "key 'origin' element " + std::to_string(i + 1) + " (" +
                               (i == 0   ? "x"
                                : i == 1 ? "y"
                                         : "yaw") +
                               ")";
      if (auto bad = number(what, v.item(i), line, xyz[i])) return bad;
      if (i < 2 && std::abs(xyz[i]) > kMaxOriginMagnitude) {
        return fail(source_, lineOf(v.item(i), line),
                    what + ": expected metres within +-1e6, got " + shown(v.item(i)));
      }
    }
    out_.origin = core::Pose2{xyz[0], xyz[1], xyz[2]};
    return std::nullopt;
  }

  std::optional<core::Error> readNegate(const infra::YamlNode& v, int line) {
    const std::string s = v.isScalar() ? v.text() : std::string();
    double num = -1.0;
    const bool numeric = toNumber(s, num);  // 0, 1, 0.0, 1.0 ...
    const auto flag = infra::yamlBool(s);
    if ((numeric && num == 0.0) || (flag && !*flag)) {
      out_.negate = false;
    } else if ((numeric && num == 1.0) || (flag && *flag)) {
      out_.negate = true;
    } else {
      return fail(source_, lineOf(v, line),
                  "key 'negate': expected 0, 1, true or false, got " + shown(v));
    }
    return std::nullopt;
  }

  std::optional<core::Error> readMode(const infra::YamlNode& v, int line) {
    const std::string s = v.isScalar() ? v.text() : std::string();
    if (s == "trinary") {
      out_.mode = MapMode::kTrinary;
    } else if (s == "scale") {
      out_.mode = MapMode::kScale;
    } else if (s == "raw") {
      out_.mode = MapMode::kRaw;
    } else {
      return fail(source_, lineOf(v, line),
                  "key 'mode': expected trinary, scale or raw, got " + shown(v));
    }
    return std::nullopt;
  }

  std::optional<core::Error> readThreshold(const std::string& key, const infra::YamlNode& v, int line,
                                           double& out) const {
    if (auto bad = number("key '" + key + "'", v, line, out)) return bad;
    if (out < 0.0 || out > 1.0) {
      return fail(source_, lineOf(v, line),
                  "key '" + key + "': expected a value in [0, 1], got " + shown(v));
    }
    return std::nullopt;
  }

  std::string_view source_;
  MapYaml out_;
};

}  // namespace

const char* modeName(MapMode mode) {
  switch (mode) {
    case MapMode::kScale:
      return "scale";
    case MapMode::kRaw:
      return "raw";
    case MapMode::kTrinary:
      break;
  }
  return "trinary";
}

core::Result<MapYaml> parseMapYaml(std::string_view text, std::string_view source) {
  auto doc = infra::parseYaml(text, source, kMaxMapYamlBytes);  // duplicates refused here
  if (!doc) return doc.error();
  return Reader(source).read(doc->root());
}

}  // namespace pecman::mapping
